"""Checks and messages the file formats share: value checks, one-line errors, JSON Schema tidy-up.

Why stdlib only: core stands on stdlib, numpy and PyYAML (docs/design.md, 'Architecture'), so every package may import
it without pulling in a validation library. The formats whose schemas are pydantic 2 models
(``sim/scene_schema.py``, ``bt/tree_schema.py``, ``agent/report.py``: pydantic because its models
export JSON Schema, ``docs/*.schema.json``, and its errors carry the path inside the document)
import pydantic themselves and wrap the checks here in a line each
(``Annotated[float, BeforeValidator(real_number), ...]``). This module reads pydantic's documented
results duck-typed and never imports it: a *model* is a class with ``model_fields`` and
``model_validate``, an *error* is one of the dicts ``ValidationError.errors()`` returns. The
demonstration format (:mod:`core.demonstrations`) is small and checked by plain code with the same
value checks and the same message style.

- :func:`real_number`, :func:`integer`, :func:`text`, :func:`flag`: a real number, never a bool or a
  string, never NaN or infinite (an integer of 400 digits is "out of range", not an
  ``OverflowError``); an integer, never a bool; text, never a number; true or false, never 0/1;
- :func:`validate_document`: validate parsed data against a model and raise the caller's
  :class:`core.errors.BadInputError` with one line: ``FILE: PATH: what was expected``, where PATH
  is written as a person reads it (:func:`path_text`: ``objects[2].position[0]``; discriminator tags
  left out), for the problem that comes first in the document (:func:`document_order`);
- :func:`schema_of`: a model's JSON Schema with standard keywords, a title and a description.
"""

from __future__ import annotations

import difflib
import math
import re
import types
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Annotated, Any, Literal, TypeVar, Union, cast, get_args, get_origin

from core.errors import BadInputError
from core.inputs import excerpt

M = TypeVar("M")


# -- value checks (a ValueError carries what was expected) ----------------------------------------

def real_number(value: object) -> float:
    """A YAML/JSON number as float; bools, strings, NaN, infinities and huge integers refused."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ValueError(f"expected a number, got {excerpt(value)}")
    try:
        number = float(value)
    except OverflowError:
        raise ValueError(f"expected a number in range, got {excerpt(value)}") from None
    if not math.isfinite(number):
        raise ValueError(f"expected a finite number, got {excerpt(value)}")
    return number


def integer(value: object) -> int:
    """An integer, never a bool (YAML's ``true`` is not 1)."""
    if isinstance(value, bool) or not isinstance(value, int):
        raise ValueError(f"expected an integer, got {excerpt(value)}")
    return value


def text(value: object) -> str:
    """A string, never a number."""
    if not isinstance(value, str):
        raise ValueError(f"expected text, got {excerpt(value)}")
    return value


def flag(value: object) -> bool:
    """true or false, never 0/1/"yes"."""
    if not isinstance(value, bool):
        raise ValueError(f"expected true or false, got {excerpt(value)}")
    return value


# -- limits that demonstrations and trees share -------------------------------------------------
# Why shared: a tree is learned from demonstrations, so a value its file would refuse must already be
# refused in the demonstration it came from (one limit per field, used by both formats).

#: A frame or object name's most characters.
MAX_NAME_CHARS = 64
#: A position's furthest offset from its frame's origin on any axis (metres): a table-top robot's
#: end effector is within a metre or two of every object.
MAX_OFFSET_M = 5.0
#: A quaternion whose length is in this range is a unit quaternion written with few digits.
UNIT_QUATERNION_NORM = (0.5, 2.0)


def frame_name(value: object) -> str:
    """A frame or object name: text of 1 to :data:`MAX_NAME_CHARS` characters, no line break or tab."""
    name = text(value)
    if not 1 <= len(name) <= MAX_NAME_CHARS:
        raise ValueError(f"expected a name of 1 to {MAX_NAME_CHARS} characters, got {excerpt(name)}")
    if not name.strip() or any(c in name for c in "\n\r\t"):
        raise ValueError(f"expected a frame or object name, got {excerpt(name)}")
    return name


def offset_m(value: object) -> float:
    """A coordinate in metres within :data:`MAX_OFFSET_M` of its frame's origin."""
    number = real_number(value)
    if not -MAX_OFFSET_M <= number <= MAX_OFFSET_M:
        raise ValueError(f"expected metres in [-{MAX_OFFSET_M:g}, {MAX_OFFSET_M:g}], got {excerpt(value)}")
    return number


def unit_quaternion(values: Sequence[float]) -> tuple[float, ...]:
    """Four finite numbers of about unit length (``math.hypot``: no overflow for huge components)."""
    norm = math.hypot(*values)
    low, high = UNIT_QUATERNION_NORM
    if not low <= norm <= high:
        raise ValueError(f"expected a unit quaternion [x, y, z, w], got one of length {norm:.3g}")
    return tuple(values)


# -- paths and messages -------------------------------------------------------------------------

_PLAIN_KEY = re.compile(r"[A-Za-z_][A-Za-z0-9_ .-]{0,60}")


def _step(path: str, part: int | str) -> str:
    """``path`` one level deeper: ``[2]`` for an index, ``.key`` for a plain key, ``['…']`` for any other."""
    if isinstance(part, int):
        return f"{path}[{part}]"
    if not _PLAIN_KEY.fullmatch(part):  # a key with a newline, a quote, 200 characters: quoted, cut
        return f"{path}[{excerpt(part)}]"
    return f"{path}.{part}" if path else part


def path_text(loc: Iterable[int | str]) -> str:
    """A location in a document as a person reads it: ``objects[2].position[0]`` ("" for the top)."""
    path = ""
    for part in loc:
        path = _step(path, part)
    return path


def unknown_key(key: object, known: Sequence[str]) -> str:
    """``unknown key 'usr'; did you mean 'user'? (known: objects, user, events)``."""
    guess = difflib.get_close_matches(key, known, n=1, cutoff=0.6) if isinstance(key, str) else []
    hint = f"; did you mean {guess[0]!r}?" if guess else ""
    return f"unknown key {excerpt(key)}{hint} (known: {', '.join(known)})"


def one_line(message: str, limit: int = 300) -> str:
    """``message`` with line breaks escaped and cut to ``limit`` characters (the contract: one short line)."""
    line = message.replace("\r", "\\r").replace("\n", "\\n")
    return line if len(line) <= limit else line[: limit - 1] + "…"


# -- pydantic's errors, read duck-typed ---------------------------------------------------------

def _unwrap(annotation: Any) -> Any:
    while get_origin(annotation) is Annotated:
        annotation = get_args(annotation)[0]
    return annotation


def _is_model(annotation: Any) -> bool:
    """A pydantic model class (what it is for us: a class with ``model_fields`` and ``model_validate``)."""
    return isinstance(annotation, type) and hasattr(annotation, "model_fields") and hasattr(annotation,
                                                                                           "model_validate")


def _fields(model: Any) -> Mapping[str, Any]:
    return cast(Mapping[str, Any], model.model_fields)


def _union_members(annotation: Any) -> tuple[Any, ...]:
    origin = get_origin(annotation)
    if origin is Union or origin is types.UnionType:
        return tuple(_unwrap(a) for a in get_args(annotation))
    return ()


def _tag_of(model: Any, discriminator: str = "type") -> tuple[str, ...]:
    field = _fields(model).get(discriminator)
    if field is None:
        return ()
    annotation = _unwrap(field.annotation)
    return tuple(str(v) for v in get_args(annotation)) if get_origin(annotation) is Literal else ()


def _walk(root: Any, loc: Sequence[int | str]) -> tuple[str, list[str]]:
    """(the path as a person reads it, the keys known where the path ends)."""
    path = ""
    current: Any = root
    for part in loc:
        current = _unwrap(current)
        members = _union_members(current)
        if members:
            tagged = [m for m in members if _is_model(m) and str(part) in _tag_of(m)]
            if tagged:  # a discriminated union: pydantic puts the tag in the path; people do not
                current = tagged[0]
                continue
            non_none = [m for m in members if m is not type(None)]
            current = non_none[0] if len(non_none) == 1 else Any
            current = _unwrap(current)
        if isinstance(part, int):
            path = _step(path, part)
            origin = get_origin(current)
            args = get_args(current)
            if origin in (list, tuple, Sequence) and args:
                current = args[part] if origin is tuple and args[-1] is not Ellipsis and part < len(args) else args[0]
            else:
                current = Any
            continue
        path = _step(path, str(part))
        if _is_model(current):
            field = _fields(current).get(str(part))
            current = field.annotation if field is not None else Any
        elif get_origin(current) is dict:
            current = get_args(current)[1] if get_args(current) else Any
        else:
            current = Any
    current = _unwrap(current)
    models = [m for m in _union_members(current) if _is_model(m)]
    if len(models) == 1:
        current = models[0]
    known: list[str] = list(_fields(current)) if _is_model(current) else []
    return path, known


def _expected(message: str) -> str:
    for prefix in ("Value error, ", "Assertion failed, "):
        if message.startswith(prefix):
            return message[len(prefix):]
    if message.startswith("Input should be "):
        return "expected " + message[len("Input should be "):]
    return message[:1].lower() + message[1:]


def describe(error: Mapping[str, Any], root: type) -> str:
    """One pydantic error dict (``ValidationError.errors()``) as ``PATH: what was expected`` (no file name)."""
    loc = tuple(error.get("loc", ()))
    kind = error.get("type", "")
    ctx = error.get("ctx") or {}
    if kind == "extra_forbidden":
        parent, known = _walk(root, loc[:-1])
        where = f"{parent}: " if parent else ""
        return f"{where}{unknown_key(str(loc[-1]), known)}"
    path, _ = _walk(root, loc)
    where = path or "top level"
    if kind == "missing":
        parent, _ = _walk(root, loc[:-1])
        if loc and isinstance(loc[-1], int):
            return f"{parent}: too few items (item [{loc[-1]}] is missing)"
        return f"{parent or 'top level'}: missing key {str(loc[-1])!r}"
    if kind == "union_tag_invalid":
        tags = [t.strip().strip("'") for t in str(ctx.get("expected_tags", "")).split(",")]
        tag = str(ctx.get("tag", ""))
        guess = difflib.get_close_matches(tag, tags, n=1, cutoff=0.6)
        hint = f"; did you mean {guess[0]!r}?" if guess else ""
        return f"{where}: unknown {ctx.get('discriminator', 'type').strip(chr(39))} {excerpt(tag)}{hint} (known: {', '.join(tags)})"
    if kind == "union_tag_not_found":
        return f"{where}: missing key {str(ctx.get('discriminator', 'type')).strip(chr(39))!r}"
    if kind in ("tuple_type", "list_type"):
        return f"{where}: expected a list, got {excerpt(error.get('input'))}"
    if kind in ("model_type", "model_attributes_type", "dict_type"):
        return f"{where}: expected a mapping, got {excerpt(error.get('input'))}"
    message = _expected(str(error.get("msg", "invalid"))).replace(" after validation", "")
    got = "" if "got " in message or kind.startswith("value_error") else f", got {excerpt(error.get('input'))}"
    return f"{where}: {message}{got}"


def document_order(error: Mapping[str, Any], data: object) -> tuple[int, ...]:
    """Where an error's location stands in ``data``: sorting by it reports the first problem in the file
    (pydantic's own order is by field); a missing key sorts after the keys that are there."""
    key: list[int] = []
    node = data
    for part in error.get("loc", ()):
        if isinstance(part, int) and isinstance(node, list) and 0 <= part < len(node):
            key.append(part)
            node = node[part]
        elif isinstance(node, dict) and part in node:
            key.append(list(node).index(part))
            node = node[part]
        elif isinstance(node, dict):
            key.append(len(node))  # a missing key: after the keys that are there
            node = None
    return tuple(key)


def validate_document(model: type[M], data: object, source: str, error: type[BadInputError]) -> M:
    """``model`` (a pydantic model class) validated from ``data``; else ``error('SOURCE: PATH: expected …')``
    for the first problem in the document."""
    if data is None:
        raise error(f"{source}: the document is empty; expected a mapping")
    validate = cast(Callable[[object], M], cast(Any, model).model_validate)
    try:
        return validate(data)
    except ValueError as exc:  # pydantic's ValidationError is a ValueError that lists its errors
        errors_of = getattr(exc, "errors", None)
        if not callable(errors_of):
            raise
        errors = list(errors_of(include_url=False))
        if not errors:
            raise
        errors.sort(key=lambda e: document_order(e, data))
        raise error(one_line(f"{source}: {describe(errors[0], model)}")) from None
    except RecursionError:  # nesting is bounded by the loader; kept so no input can reach exit 3
        raise error(f"{source}: nested too deeply") from None


# -- JSON Schema --------------------------------------------------------------------------------

_BOUNDS = {"ge": "minimum", "le": "maximum", "gt": "exclusiveMinimum", "lt": "exclusiveMaximum"}


def _json_schema_keywords(node: Any) -> Any:
    """pydantic writes a bound behind a BeforeValidator as ``ge``/``le``; JSON Schema says ``minimum``…"""
    if isinstance(node, list):
        return [_json_schema_keywords(v) for v in node]
    if not isinstance(node, dict):
        return node
    numeric = node.get("type") in ("number", "integer")
    return {(_BOUNDS.get(k, k) if numeric else k): _json_schema_keywords(v) for k, v in node.items()}


def schema_of(model: type, title: str, description: str) -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of ``model`` (a pydantic model class) for editors, titled."""
    raw = cast(dict[str, Any], cast(Any, model).model_json_schema(mode="validation"))
    schema = cast(dict[str, Any], _json_schema_keywords(raw))
    return {"$schema": "https://json-schema.org/draft/2020-12/schema", "title": title,
            "description": description, **{k: v for k, v in schema.items() if k not in ("title", "description")}}


__all__ = ["real_number", "integer", "text", "flag", "path_text", "unknown_key", "one_line", "describe",
           "document_order", "validate_document", "schema_of"]
