"""A YAML loader for files people write: no aliases, no duplicate keys, bounded nesting.

Why not ``yaml.safe_load``: it is safe from code execution, not from the rest. A 1 KB alias bomb
expands to gigabytes (and its error message quoted the expansion); an alias cycle or 900 nested
lists overflow the recursion limit; and a key given twice silently keeps the last value
(``category`` twice in one object, ``objects`` twice in one scene). None of our formats needs
anchors, aliases or merge keys, so they are refused outright:

- an alias (``*name``) or a merge key (``<<``) is an error naming its line;
- a mapping that repeats a key is an error naming the key and both lines;
- nesting deeper than :data:`MAX_DEPTH` mappings and lists is an error (our deepest real file, a
  learned tree, nests about 20 deep; the loader's own recursion stays far below Python's limit);
- an integer written with more than :data:`MAX_INT_DIGITS` characters is an error naming its line:
  Python refuses to convert (or print) one of over 4300 digits. A shorter one is loaded, and the
  schema then says which field is out of range.

:func:`load_yaml_file` adds the rules of :mod:`core.inputs` (regular file, size cap). Errors are
:class:`YamlError` (a :class:`core.errors.BadInputError`, exit 2) or the caller's subclass, one
line: ``FILE: line N: what``.
"""

from __future__ import annotations

import os
from typing import Any

import yaml

from core.errors import BadInputError
from core.inputs import excerpt, read_input_text

#: The deepest nesting of mappings and lists a file may have.
MAX_DEPTH = 64
#: The longest integer a file may write (characters, sign and underscores included): below Python's
#: own limit on converting text to int (``sys.int_info.default_max_str_digits``, 4300).
MAX_INT_DIGITS = 4000


class YamlError(BadInputError, ValueError):
    """A YAML text that is malformed or uses what our formats refuse (aliases, duplicate keys)."""


class _RefusedError(Exception):
    """Raised inside the loader; turned into the caller's error with the file name."""

    def __init__(self, line: int | None, message: str) -> None:
        super().__init__(message)
        self.line = line
        self.message = message


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader that refuses aliases and merge keys, repeated keys, and deep nesting."""

    max_depth = MAX_DEPTH

    def __init__(self, stream: str) -> None:
        super().__init__(stream)
        self._depth = 0

    def compose_node(self, parent: yaml.Node | None, index: int) -> yaml.Node | None:
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()  # type: ignore[no-untyped-call]
            raise _RefusedError(event.start_mark.line + 1,
                           f"aliases (*{str(event.anchor)[:20]}) are not accepted; write the value out")
        if self.check_event(yaml.MappingStartEvent, yaml.SequenceStartEvent):
            self._depth += 1
            if self._depth > self.max_depth:
                event = self.peek_event()  # type: ignore[no-untyped-call]
                raise _RefusedError(event.start_mark.line + 1, f"nested more than {self.max_depth} levels deep")
            try:
                return super().compose_node(parent, index)
            finally:
                self._depth -= 1
        return super().compose_node(parent, index)

    def construct_yaml_int(self, node: yaml.ScalarNode) -> int:
        text = str(node.value)
        if len(text) > MAX_INT_DIGITS:
            raise _RefusedError(node.start_mark.line + 1,
                                f"an integer of {len(text)} characters; at most {MAX_INT_DIGITS} are accepted")
        return int(super().construct_yaml_int(node))

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        seen: dict[Any, int] = {}
        for key_node, _ in node.value:
            line = key_node.start_mark.line + 1
            if key_node.tag == "tag:yaml.org,2002:merge":
                raise _RefusedError(line, "merge keys (<<) are not accepted; write the keys out")
            key = self.construct_object(key_node, deep=True)
            try:
                hash(key)
            except TypeError:
                raise _RefusedError(line, "a mapping key must be a plain value, not a list or mapping") from None
            if key in seen:
                raise _RefusedError(line, f"key {excerpt(key)} given twice (lines {seen[key]} and {line})")
            seen[key] = line
        return super().construct_mapping(node, deep=deep)


def load_yaml(text: str, source: str, error: type[BadInputError] = YamlError, max_depth: int = MAX_DEPTH) -> Any:
    """Parse ``text`` (from ``source``, for messages) with the strict loader; ``error`` on any problem."""
    try:
        loader = _StrictLoader(text)  # the reader checks every character here, before parsing
    except yaml.reader.ReaderError as exc:
        raise error(f"{source}: character {exc.position}: #x{exc.character:04x} is a control character YAML "
                    "does not allow") from None
    loader.max_depth = max_depth
    try:
        return loader.get_single_data()
    except _RefusedError as exc:
        where = f"line {exc.line}: " if exc.line else ""
        raise error(f"{source}: {where}{exc.message}") from None
    except yaml.reader.ReaderError as exc:
        raise error(f"{source}: character {exc.position}: #x{exc.character:04x} is a control character YAML "
                    "does not allow") from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"line {mark.line + 1}: " if mark is not None else ""
        problem = (exc.problem or exc.context or "malformed").strip()
        raise error(f"{source}: {where}malformed YAML ({excerpt(problem, 60).strip(chr(39))})") from None
    except yaml.YAMLError as exc:
        raise error(f"{source}: malformed YAML ({excerpt(str(exc), 60)})") from None
    except RecursionError:  # cannot happen below MAX_DEPTH; kept so no input can reach exit 3
        raise error(f"{source}: nested too deeply") from None
    finally:
        loader.dispose()


_StrictLoader.add_constructor("tag:yaml.org,2002:int", _StrictLoader.construct_yaml_int)


def load_yaml_file(path: str | os.PathLike[str], what: str, error: type[BadInputError] = YamlError,
                   max_bytes: int | None = None) -> Any:
    """Read a regular file of kind ``what`` (size cap of :data:`core.inputs.MAX_BYTES`) and parse it."""
    text = read_input_text(path, what, max_bytes=max_bytes, error=error)
    return load_yaml(text, os.fspath(path), error)
