"""Reading scene YAML: PyYAML's safe loader, with the scalars of YAML 1.2 and no duplicate keys.

Every scene-layer reader of a scene file goes through :func:`read_yaml` (a file) or
:func:`parse_yaml` (its text), which differ from ``yaml.safe_load`` in four ways:

- **Duplicate keys are errors**, at any depth: ``path.curve.type: duplicate key, first at
  line 9, again at line 11`` (plain YAML keeps the last one silently).
- **Numbers follow the YAML 1.2 core schema**, so ``1e6``, ``1e-1``, ``-2E+3``, ``.5``,
  ``+1.0``, ``1.`` are floats (YAML 1.1 wants a dot and a signed exponent: ``1.0e+6``) and
  ``0o17`` (octal), ``0x1F`` (hex) are ints; ``.inf``, ``-.inf``, ``.nan`` are floats, which
  the field readers refuse as not finite. Kept from YAML 1.1, since no reading changes:
  ``_`` between digits (``1_000``), ``0b101`` (binary), signs on hex and binary. Dropped:
  base-60 numbers (``1:30`` is the text '1:30', not 90), and the ``=`` value key (a plain
  ``=`` is text, not an error). An integer with a leading zero
  whose YAML 1.1 (octal) and 1.2 (decimal) readings differ, such as ``010`` (8 or 10), is
  an error that asks for one spelling; ``007`` is 7 either way and ``09`` is 9.
- **Booleans follow YAML 1.2**: only ``true`` / ``false`` (also ``True``, ``TRUE``,
  ``False``, ``FALSE``). YAML 1.1's ``yes``, ``no``, ``on``, ``off`` are text, so a name or
  a mount written ``no`` stays 'no'; a boolean field given ``yes`` is refused with the fix
  "write true" by :meth:`placement.scene.fields.Fields.boolean`. No shipped scene used them.
- **Every failure is one** :class:`~placement.errors.SceneError` **line** naming the file,
  the line and the column (``scene.yaml: line 4: not valid YAML at column 9: mapping values
  are not allowed here; fix: ...``), including bad text encodings, control characters and
  explicitly tagged values that do not convert (``!!float abc``).

Nulls (``~``, ``null``, empty), strings, timestamps (``2026-12-15``), anchors, aliases and
merge keys (``<<: *defaults``, whose keys an explicit key may override) read as before.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

import yaml
from yaml.constructor import ConstructorError, SafeConstructor
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from placement.errors import SceneError, one_line

__all__ = ["SceneLoader", "parse_yaml", "read_yaml"]

_BOOL = "tag:yaml.org,2002:bool"
_INT = "tag:yaml.org,2002:int"
_FLOAT = "tag:yaml.org,2002:float"
_MERGE = "tag:yaml.org,2002:merge"
_VALUE = "tag:yaml.org,2002:value"
_TIMESTAMP = "tag:yaml.org,2002:timestamp"

_FIX_SYNTAX = "check the indentation, the brackets and the quotes there"

_BOOL_RE = re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$")
_INT_RE = re.compile(
    r"""^(?:[-+]?[0-9][0-9_]*
        |0o[0-7_]+
        |[-+]?0x[0-9a-fA-F_]+
        |[-+]?0b[01_]+)$""",
    re.X,
)
_FLOAT_RE = re.compile(
    r"""^(?:[-+]?(?:\.[0-9][0-9_]*|[0-9][0-9_]*\.[0-9_]*)(?:[eE][-+]?[0-9]+)?
        |[-+]?[0-9][0-9_]*[eE][-+]?[0-9]+
        |[-+]?\.(?:inf|Inf|INF)
        |\.(?:nan|NaN|NAN))$""",
    re.X,
)


class _BadScalar(ConstructorError):  # noqa: N818 (internal: becomes a SceneError here)
    """A scalar that does not convert to its type, with the fix for the message."""

    def __init__(self, node: Node, problem: str, fix: str) -> None:
        super().__init__(None, None, problem, node.start_mark)
        self.fix = fix


def _short(text: str, limit: int = 40) -> str:
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _int_value(text: str, node: Node) -> int:
    """The YAML 1.2 value of an int scalar (see the module docstring)."""
    digits = text.replace("_", "")
    sign = -1 if digits.startswith("-") else 1
    body = digits.lstrip("+-")
    try:
        for prefix, base in (("0x", 16), ("0o", 8), ("0b", 2)):
            if body.startswith(prefix):
                return sign * int(body[2:], base)
        value = sign * int(body, 10)
    except ValueError:
        if body.isdigit():  # beyond Python's limit on the digits of an int
            raise _BadScalar(
                node, f"an integer of {len(body)} digits is out of range", "write a smaller number"
            ) from None
        raise _BadScalar(
            node,
            f"{_short(text)!r} is not an integer",
            "write digits, e.g. 3, or drop the !!int tag",
        ) from None
    if len(body) > 1 and body[0] == "0" and re.fullmatch(r"[0-7]+", body):
        octal = sign * int(body, 8)
        if octal != value:
            raise _BadScalar(
                node,
                f"{text} is ambiguous: YAML 1.1 reads octal {octal}, YAML 1.2 decimal {value}",
                f"write {value}, or 0o{body.lstrip('0')} for octal {octal}, or quote it for text",
            )
    return value


def _float_value(text: str, node: Node) -> float:
    """The value of a float scalar: YAML 1.2 spellings, and ``_`` between digits."""
    digits = text.replace("_", "")
    special = {".inf": math.inf, "+.inf": math.inf, "-.inf": -math.inf, ".nan": math.nan}
    if digits.lower() in special:
        return special[digits.lower()]
    try:
        return float(digits)
    except ValueError:
        raise _BadScalar(
            node,
            f"{_short(text)!r} is not a number",
            "write e.g. 0.5 or 1e-3, or drop the !!float tag",
        ) from None


class SceneLoader(yaml.SafeLoader):
    """``yaml.SafeLoader`` with the YAML 1.2 core schema's booleans and numbers.

    Duplicate keys are found by :func:`parse_yaml`, which walks the composed node tree
    before constructing it (so that the message can give the dotted path of the key).
    """

    def construct_yaml_int(self, node: Node) -> int:
        return _int_value(str(self.construct_scalar(node)), node)

    def construct_yaml_float(self, node: Node) -> float:
        return _float_value(str(self.construct_scalar(node)), node)

    def construct_yaml_bool(self, node: Node) -> bool:
        text = str(self.construct_scalar(node))
        if not _BOOL_RE.match(text):
            problem = f"{_short(text)!r} is not true or false"
            raise _BadScalar(node, problem, "write true or false")
        return text.lower() == "true"

    def construct_yaml_timestamp(self, node: Node) -> Any:
        try:
            return SafeConstructor.construct_yaml_timestamp(self, node)
        except (ValueError, AttributeError, TypeError, OverflowError):
            text = self.construct_scalar(node)
            raise _BadScalar(
                node, f"{_short(text)!r} is not a date", "write YYYY-MM-DD, or quote it for text"
            ) from None


# The implicit resolvers of SafeLoader without YAML 1.1's bool, int, float and '=' (value)
# ones, then the YAML 1.2 ones (ints before floats: a float needs a dot or an exponent).
SceneLoader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in resolvers if tag not in (_BOOL, _INT, _FLOAT, _VALUE)]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
SceneLoader.add_implicit_resolver(_BOOL, _BOOL_RE, list("tTfF"))
SceneLoader.add_implicit_resolver(_INT, _INT_RE, list("-+0123456789"))
SceneLoader.add_implicit_resolver(_FLOAT, _FLOAT_RE, list("-+0123456789."))
SceneLoader.add_constructor(_INT, SceneLoader.construct_yaml_int)
SceneLoader.add_constructor(_FLOAT, SceneLoader.construct_yaml_float)
SceneLoader.add_constructor(_BOOL, SceneLoader.construct_yaml_bool)
SceneLoader.add_constructor(_TIMESTAMP, SceneLoader.construct_yaml_timestamp)


def _key_name(key: Any) -> str:
    return key if isinstance(key, str) else repr(key)


def _duplicates(
    loader: SceneLoader, root: Node
) -> list[tuple[tuple[int, int], str, tuple[int, int]]]:
    """((line, column) of the repeat, dotted key, (line, column) of the first) for every
    repeated key, 0-based, in the order of the repeats in the file.

    Keys compare as Python dict keys do (``1``, ``1.0`` and ``true`` collide), since that
    is what a repeat would overwrite. Merge keys (``<<``) are not compared with the keys
    they merge: an explicit key overriding a merged one is what merging is for.
    """
    found: list[tuple[tuple[int, int], str, tuple[int, int]]] = []
    seen: set[int] = set()
    stack: list[tuple[Node, str]] = [(root, "")]
    while stack:
        node, where = stack.pop()
        if id(node) in seen:  # an alias: checked where its anchor is
            continue
        seen.add(id(node))
        children: list[tuple[Node, str]] = []
        if isinstance(node, MappingNode):
            first: dict[Any, tuple[int, int]] = {}
            for key_node, value_node in node.value:
                if key_node.tag == _MERGE:
                    children.append((value_node, where))
                    continue
                name = "?"
                if isinstance(key_node, ScalarNode):
                    key = loader.construct_object(key_node)
                    name = _key_name(key)
                    mark = key_node.start_mark
                    try:
                        earlier = first.get(key)
                        if earlier is None:
                            first[key] = (mark.line, mark.column)
                    except TypeError:  # unhashable: the constructor reports it
                        earlier = None
                    if earlier is not None:
                        dotted = f"{where}.{name}" if where else name
                        found.append(((mark.line, mark.column), dotted, earlier))
                children.append((value_node, f"{where}.{name}" if where else name))
        elif isinstance(node, SequenceNode):
            children = [(item, f"{where}[{i}]") for i, item in enumerate(node.value)]
        stack.extend(reversed(children))
    return sorted(found)


def _line_col(text: str, position: int) -> tuple[int, int]:
    before = text[:position]
    return before.count("\n") + 1, position - (before.rfind("\n") + 1) + 1


def parse_yaml(text: str, file: str | Path) -> Any:
    """The data of the YAML ``text`` of ``file`` (rules in the module docstring).

    Args:
        text: The file's text.
        file: The file, named in the messages.

    Raises:
        SceneError: One line naming the file, the line and column (or the dotted key, for a
            duplicate) and the fix.
    """
    loader: SceneLoader | None = None
    try:
        loader = SceneLoader(text)
        root = loader.get_single_node()
        if root is None:
            return None
        repeats = _duplicates(loader, root)
        if repeats:
            (line, col), dotted, (line0, col0) = repeats[0]
            first, again = f"line {line0 + 1}", f"line {line + 1}"
            if line == line0:
                first, again = f"{first} column {col0 + 1}", f"{again} column {col + 1}"
            raise SceneError(
                f"{file}: {dotted}: duplicate key, first at {first}, again at {again}; "
                "fix: keep one of the two (YAML would let the last one win silently)"
            )
        return loader.construct_document(root)
    except _BadScalar as exc:
        mark = exc.problem_mark
        raise SceneError(
            f"{file}: line {mark.line + 1}: not a valid value at column {mark.column + 1}: "
            f"{one_line(exc.problem)}; fix: {exc.fix}"
        ) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"line {mark.line + 1}" if mark is not None else "line ?"
        column = f" at column {mark.column + 1}" if mark is not None else ""
        problem = one_line(exc.problem or exc.context or type(exc).__name__)
        context = ""
        if exc.context and exc.problem and exc.context_mark is not None:
            context = f" ({one_line(exc.context)} at line {exc.context_mark.line + 1})"
        raise SceneError(
            f"{file}: {where}: not valid YAML{column}: {problem}{context}; fix: {_FIX_SYNTAX}"
        ) from None
    except yaml.reader.ReaderError as exc:
        line, col = _line_col(text, exc.position)
        char = exc.character if isinstance(exc.character, int) else ord(str(exc.character)[0])
        raise SceneError(
            f"{file}: line {line}: not valid YAML at column {col}: character #x{char:04x} "
            f"({one_line(exc.reason)}); fix: remove it (YAML allows no control characters)"
        ) from None
    except yaml.YAMLError as exc:  # no other kinds today; kept to one line all the same
        raise SceneError(f"{file}: not valid YAML: {one_line(exc)}; fix: {_FIX_SYNTAX}") from None
    except RecursionError:
        raise SceneError(
            f"{file}: not valid YAML: nested too deeply; fix: flatten the structure"
        ) from None
    finally:
        if loader is not None:
            loader.dispose()


def read_yaml(file: str | Path) -> Any:
    """The data of the YAML file ``file`` (rules in the module docstring).

    Raises:
        SceneError: One line: the file is missing, unreadable, not UTF-8 or not valid YAML.
    """
    path = Path(file)
    if not path.is_file():
        raise SceneError(f"{file}: scene file not found; fix: check the path")
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise SceneError(
            f"{file}: cannot be read ({one_line(exc)}); fix: check the file's permissions"
        ) from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise SceneError(
            f"{file}: line {line}: not UTF-8 text (byte 0x{data[exc.start]:02x}); "
            "fix: save the file as UTF-8"
        ) from None
    return parse_yaml(text, file)
