"""Schemas for our file formats: shared field types, and pydantic errors turned into one line.

Why pydantic 2: it is the ecosystem's default validation library, its models export JSON Schema
(``docs/*.schema.json``, so editors check a scene or a tree as it is written), and its errors carry
the path inside the document. Each format keeps its model next to its parser (``sim/scene_schema.py``,
``bt/tree_schema.py``, ``core/demonstrations.py``, ``agent/report.py``); this module holds what they
share:

- :data:`FiniteFloat` and friends: a real number, never a bool or a string, never NaN or infinite
  (an integer of 400 digits is "out of range", not an ``OverflowError``);
- :class:`StrictModel`: unknown keys refused (with the nearest known key), nothing coerced;
- :func:`validate_document`: validate parsed data against a model and raise the caller's
  :class:`core.errors.BadInputError` with one line: ``FILE: PATH: what was expected``, where PATH
  is written as a person reads it (``objects[2].position[0]``; discriminator tags left out).

pydantic is therefore one of core's allowed third-party imports (with numpy and PyYAML).
"""

from __future__ import annotations

import difflib
import math
import re
import types
from collections.abc import Mapping, Sequence
from typing import Annotated, Any, Literal, TypeVar, Union, get_args, get_origin

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationError

from core.errors import BadInputError
from core.inputs import excerpt

M = TypeVar("M", bound=BaseModel)


def _real_number(value: Any) -> float:
    """A YAML/JSON number as float; bools, strings and huge integers refused (before pydantic)."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ValueError(f"expected a number, got {excerpt(value)}")
    try:
        number = float(value)
    except OverflowError:
        raise ValueError(f"expected a number in range, got {excerpt(value)}") from None
    if not math.isfinite(number):
        raise ValueError(f"expected a finite number, got {excerpt(value)}")
    return number


def _integer(value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise ValueError(f"expected an integer, got {excerpt(value)}")
    return value


def _text(value: Any) -> str:
    if not isinstance(value, str):
        raise ValueError(f"expected text, got {excerpt(value)}")
    return value


def _flag(value: Any) -> bool:
    if not isinstance(value, bool):
        raise ValueError(f"expected true or false, got {excerpt(value)}")
    return value


#: A finite real number (int or float in the file), never a bool or a string.
FiniteFloat = Annotated[float, BeforeValidator(_real_number), Field(allow_inf_nan=False)]
#: An integer, never a bool.
StrictInteger = Annotated[int, BeforeValidator(_integer)]
#: A string, never a number.
Text = Annotated[str, BeforeValidator(_text), Field(max_length=200)]
#: true or false, never 0/1/"yes".
Flag = Annotated[bool, BeforeValidator(_flag)]


class StrictModel(BaseModel):
    """A file-format model: unknown keys refused, frozen, validated on assignment."""

    model_config = ConfigDict(extra="forbid", frozen=True, validate_default=True)


# -- error formatting ---------------------------------------------------------------------------

def _unwrap(annotation: Any) -> Any:
    while get_origin(annotation) is Annotated:
        annotation = get_args(annotation)[0]
    return annotation


def _is_model(annotation: Any) -> bool:
    return isinstance(annotation, type) and issubclass(annotation, BaseModel)


def _union_members(annotation: Any) -> tuple[Any, ...]:
    origin = get_origin(annotation)
    if origin is Union or origin is types.UnionType:
        return tuple(_unwrap(a) for a in get_args(annotation))
    return ()


def _tag_of(model: type[BaseModel], discriminator: str = "type") -> tuple[str, ...]:
    field = model.model_fields.get(discriminator)
    if field is None:
        return ()
    annotation = _unwrap(field.annotation)
    return tuple(str(v) for v in get_args(annotation)) if get_origin(annotation) is Literal else ()


_PLAIN_KEY = re.compile(r"[A-Za-z_][A-Za-z0-9_ .-]{0,60}")


def _walk(root: type[BaseModel], loc: Sequence[int | str]) -> tuple[str, list[str]]:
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
            path += f"[{part}]"
            origin = get_origin(current)
            args = get_args(current)
            if origin in (list, tuple, Sequence) and args:
                current = args[part] if origin is tuple and args[-1] is not Ellipsis and part < len(args) else args[0]
            else:
                current = Any
            continue
        name = str(part)
        if not _PLAIN_KEY.fullmatch(name):  # a key with a newline, a quote, 200 characters: quoted, cut
            path += f"[{excerpt(name)}]"
        else:
            path += f".{name}" if path else name
        if _is_model(current):
            field = current.model_fields.get(str(part))
            current = field.annotation if field is not None else Any
        elif get_origin(current) is dict:
            current = get_args(current)[1] if get_args(current) else Any
        else:
            current = Any
    current = _unwrap(current)
    models = [m for m in _union_members(current) if _is_model(m)]
    if len(models) == 1:
        current = models[0]
    known: list[str] = list(current.model_fields) if _is_model(current) else []
    return path, known


def _known_at(root: type[BaseModel], loc: Sequence[int | str]) -> list[str]:
    return _walk(root, loc)[1]


def _expected(message: str) -> str:
    for prefix in ("Value error, ", "Assertion failed, "):
        if message.startswith(prefix):
            return message[len(prefix):]
    if message.startswith("Input should be "):
        return "expected " + message[len("Input should be "):]
    return message[:1].lower() + message[1:]


def describe(error: Mapping[str, Any], root: type[BaseModel]) -> str:
    """One pydantic error as ``PATH: what was expected`` (no file name)."""
    loc = tuple(error.get("loc", ()))
    kind = error.get("type", "")
    ctx = error.get("ctx") or {}
    if kind == "extra_forbidden":
        parent, known = _walk(root, loc[:-1])
        key = str(loc[-1])
        guess = difflib.get_close_matches(key, known, n=1, cutoff=0.6)
        hint = f"; did you mean {guess[0]!r}?" if guess else ""
        where = f"{parent}: " if parent else ""
        return f"{where}unknown key {excerpt(key)}{hint} (known: {', '.join(known)})"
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


def one_line(message: str, limit: int = 300) -> str:
    """``message`` with line breaks escaped and cut to ``limit`` characters (the contract: one short line)."""
    text = message.replace("\r", "\\r").replace("\n", "\\n")
    return text if len(text) <= limit else text[: limit - 1] + "…"


def validate_document(model: type[M], data: Any, source: str, error: type[BadInputError]) -> M:
    """``model`` validated from ``data``; else ``error('SOURCE: PATH: expected …')`` for the first problem."""
    if data is None:
        raise error(f"{source}: the document is empty; expected a mapping")
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        errors = exc.errors(include_url=False)
        errors.sort(key=lambda e: _order(e, data))
        raise error(one_line(f"{source}: {describe(errors[0], model)}")) from None
    except RecursionError:  # nesting is bounded by the loader; kept so no input can reach exit 3
        raise error(f"{source}: nested too deeply") from None


def _order(error: Mapping[str, Any], data: Any) -> tuple[int, ...]:
    """Errors in document order: the first in the file is reported (pydantic's own order is by field)."""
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


_BOUNDS = {"ge": "minimum", "le": "maximum", "gt": "exclusiveMinimum", "lt": "exclusiveMaximum"}


def _json_schema_keywords(node: Any) -> Any:
    """pydantic writes a bound behind a BeforeValidator as ``ge``/``le``; JSON Schema says ``minimum``…"""
    if isinstance(node, list):
        return [_json_schema_keywords(v) for v in node]
    if not isinstance(node, dict):
        return node
    numeric = node.get("type") in ("number", "integer")
    return {(_BOUNDS.get(k, k) if numeric else k): _json_schema_keywords(v) for k, v in node.items()}


def schema_of(model: type[BaseModel], title: str, description: str) -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of ``model`` for editors, with a title and a description."""
    schema = _json_schema_keywords(model.model_json_schema(mode="validation"))
    schema = {"$schema": "https://json-schema.org/draft/2020-12/schema", "title": title,
              "description": description, **{k: v for k, v in schema.items() if k not in ("title", "description")}}
    return schema


__all__ = ["FiniteFloat", "StrictInteger", "Text", "Flag", "StrictModel", "describe", "validate_document",
           "schema_of"]
