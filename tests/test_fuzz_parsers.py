"""Fuzzed parsers (Hypothesis): scenes, trees, demonstration files, answers files and WAV headers.

Each property generates documents from scratch and mutates valid ones (a leaf replaced by any
YAML value, a key dropped, renamed or added, the text cut or spliced with YAML syntax), feeds them
to the parser in this process, and asserts the contract: the input is accepted, or refused with
the format's :class:`core.errors.BadInputError` whose message is one short line. Any other
exception (the exit 3 of the command line), a traceback, a message of several lines, more than
the deadline or more than :data:`MAX_PEAK_BYTES` of memory fails. A few cases run the real
command line as a process.

Budgets: :data:`FAST` examples per property in the default suite (fixed), :data:`SLOW` new ones in
``-m slow`` (a fresh random seed each run, so every CI run explores other inputs), and ``CLI_SLOW``
command-line processes; ``CLARIFY_BT_FUZZ_EXAMPLES=N`` raises the slow budget for a long hunt.
Failures they found are pinned as ``@example`` regressions (see each property).
"""

from __future__ import annotations

import copy
import math
import os
import struct
import subprocess
import sys
import tracemalloc
from collections import Counter
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from agent.users.answers import AnswersFileError, read_answers
from bt.export import export_tree
from bt.tree_spec import TreeFileError, ascii_tree, load_tree
from core.demonstrations import DemonstrationError, load_action
from core.errors import BadInputError
from sim.scene import Scene, SceneError, load_scene
from speech.errors import AudioFileError
from speech.wav import read_wav

REPO = Path(__file__).resolve().parent.parent
FILES = REPO / "tests" / "bad_inputs" / "files"
FAST = 60
#: 2000 per property took 190 s of the slow job on a busy 2-core machine; 500 (and 12 processes, not 40) a run,
#: each run with new inputs, took 15 s and 11 s there.
SLOW = int(os.environ.get("CLARIFY_BT_FUZZ_EXAMPLES", "500"))
CLI_SLOW = max(1, SLOW // 40)
MAX_PEAK_BYTES = 64 << 20
#: How many inputs each property ran in this session (printed at the end with ``-s``).
RAN: Counter[str] = Counter()

SCENE = yaml.safe_load((FILES / "scene_ok.yaml").read_text())
TREE = yaml.safe_load((FILES / "tree.yaml").read_text())
FRAMES = ("banana", "bowl", "abb_yumi_base_link")
ACTION = {"type": "pick",
          "vec_pos": {"abb_yumi_base_link": [0.555, -0.173, 0.023], "banana": [-0.004, 0.009, -0.013],
                      "bowl": [0.047, -0.025, -0.217]},
          "vec_quat": {f: [0.95, -0.3, -0.01, -0.02] for f in FRAMES}}

# -- strategies ---------------------------------------------------------------------------------

scalars = st.one_of(
    st.none(), st.booleans(), st.integers(), st.integers(min_value=-(10**400), max_value=10**400),
    st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=30),
    st.sampled_from(["banana", "bowl", "apple", "sequence", "pick", "sphere", "cylinder", "nan", "1e400",
                     "objects", "position", "type", "children", ".inf", "", "~"]),
)
values = st.recursive(scalars, lambda inner: st.one_of(
    st.lists(inner, max_size=5), st.dictionaries(st.one_of(st.text(max_size=12), st.integers()), inner, max_size=5)),
    max_leaves=20)


def _paths(node: Any, prefix: tuple = ()) -> list[tuple]:
    out = [prefix]
    if isinstance(node, dict):
        for k, v in node.items():
            out += _paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += _paths(v, prefix + (i,))
    return out


@st.composite
def mutated(draw: st.DrawFn, base: Any) -> Any:
    """``base`` with one to three edits: a value replaced, a key dropped, renamed or added, a list item duplicated."""
    doc = copy.deepcopy(base)
    for _ in range(draw(st.integers(1, 3))):
        paths = _paths(doc)
        path = draw(st.sampled_from(paths))
        if not path:
            doc = draw(values) if draw(st.integers(0, 9)) == 0 else doc
            continue
        parent = doc
        for part in path[:-1]:
            parent = parent[part]
        key = path[-1]
        action = draw(st.sampled_from(["replace", "drop", "rename", "add", "duplicate"]))
        if action == "replace":
            parent[key] = draw(values)
        elif action == "drop":
            del parent[key]
        elif action == "rename" and isinstance(parent, dict):
            parent[draw(st.text(max_size=10))] = parent.pop(key)
        elif action == "add" and isinstance(parent, dict):
            parent[draw(st.text(max_size=10))] = draw(values)
        elif action == "duplicate" and isinstance(parent, list):
            parent.append(copy.deepcopy(parent[key]))
    return doc


@st.composite
def yaml_texts(draw: st.DrawFn, base: Any) -> str:
    """A valid document's YAML text, cut, spliced with YAML syntax or left alone."""
    text = yaml.safe_dump(draw(mutated(base)) if draw(st.booleans()) else base, sort_keys=False)
    splice = draw(st.sampled_from(["", "&a ", "*a", "<<: ", "!!python/object:os.system ", "{", "[", "]", ": ", "\t",
                                   "- ", "? ", "%YAML 1.1\n", "---\n", "\x00", "\ufeff", "'", '"', "#", "\n  "]))
    at = draw(st.integers(0, len(text)))
    cut = draw(st.integers(0, 3))
    return text[:at] + splice + text[at + cut:]


def _check_refusal(exc: BaseException, kind: type[BaseException]) -> None:
    assert isinstance(exc, kind), f"{type(exc).__name__}: {exc}"
    message = str(exc)
    assert message and "\n" not in message and len(message) < 400, message
    assert "Traceback" not in message


def _bounded(run: Any) -> None:
    tracemalloc.start()
    try:
        run()
    finally:
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
    assert peak < MAX_PEAK_BYTES, f"peak {peak / 1e6:.0f} MB"


def _fuzz(name: str, strategy: st.SearchStrategy, check: Any, budget: int, examples: tuple = ()) -> None:
    def body(value: Any) -> None:
        RAN[name] += 1
        check(value)

    for args in examples:
        body = example(args)(body)
    run = settings(max_examples=budget, deadline=5000, database=None, derandomize=budget <= FAST,
                   suppress_health_check=list(HealthCheck))(given(strategy)(body))
    run()


# -- properties ---------------------------------------------------------------------------------

def check_scene_document(doc: Any) -> None:
    try:
        scene = Scene.from_dict(doc, "fuzz.yaml", check_reach=False, check_view=False)
    except BadInputError as exc:
        _check_refusal(exc, SceneError)
        return
    assert scene.objects and all(math.isfinite(o.x_m) and math.isfinite(o.yaw_deg) for o in scene.objects)


def check_scene_text(text: str, tmp: Path) -> None:
    path = tmp / "scene.yaml"
    path.write_text(text, encoding="utf-8")
    try:
        _bounded(lambda: load_scene(path, check_reach=False, check_view=False))
    except BadInputError as exc:
        _check_refusal(exc, SceneError)


def check_tree_text(text: str, tmp: Path) -> None:
    path = tmp / "tree.yaml"
    path.write_text(text, encoding="utf-8")
    try:
        tree = load_tree(path)
    except BadInputError as exc:
        _check_refusal(exc, TreeFileError)
        return
    ascii_tree(tree)  # an accepted tree renders and exports
    for fmt in ("paper", "btcpp", "yaml"):
        export_tree(tree, fmt)


def check_action(doc: Any, tmp: Path) -> None:
    path = tmp / "data_1.yaml"
    path.write_text(yaml.safe_dump(doc) if not isinstance(doc, str) else doc, encoding="utf-8")
    try:
        action = load_action(path, FRAMES)
    except BadInputError as exc:
        _check_refusal(exc, DemonstrationError)
        return
    assert all(np.all(np.isfinite(action.position(f))) for f in FRAMES)


def check_answers(lines: list[str], tmp: Path) -> None:
    path = tmp / "answers.txt"
    path.write_text("\n".join(lines), encoding="utf-8")
    try:
        answers = read_answers(path)
    except BadInputError as exc:
        _check_refusal(exc, AnswersFileError)
        return
    assert all("\n" not in a for a in answers)


@st.composite
def wav_files(draw: st.DrawFn) -> bytes:
    """RIFF files with every header field drawn, most near valid, some wild; data of any length."""
    channels = draw(st.one_of(st.integers(0, 3), st.integers(0, 0xFFFF)))
    rate = draw(st.one_of(st.sampled_from([1, 7, 8000, 16000, 44100, 192000, 192001]), st.integers(0, 2**32 - 1)))
    bits = draw(st.sampled_from([0, 1, 8, 12, 16, 24, 32, 64, 0xFFFF]))
    audio_format = draw(st.sampled_from([1, 3, 0xFFFE, 0, 2]))
    block = max(1, channels) * max(1, bits) // 8
    data = draw(st.binary(max_size=2048))
    claim = draw(st.one_of(st.just(len(data)), st.integers(0, 2**32 - 1)))
    fmt_size = draw(st.sampled_from([16, 18, 2, 40, 0]))
    fmt = struct.pack("<HHIIHH", audio_format, channels, rate, (rate * block) & 0xFFFFFFFF, block & 0xFFFF, bits)
    fmt = (fmt + b"\x00" * 40)[:fmt_size]
    body = b"WAVE" + b"fmt " + struct.pack("<I", fmt_size) + fmt + b"data" + struct.pack("<I", claim) + data
    riff = draw(st.one_of(st.just(len(body)), st.integers(0, 2**32 - 1)))
    blob = b"RIFF" + struct.pack("<I", riff) + body
    cut = draw(st.integers(0, len(blob)))
    return blob[:cut] if draw(st.integers(0, 4)) == 0 else blob


def check_wav(blob: bytes, tmp: Path) -> None:
    path = tmp / "a.wav"
    path.write_bytes(blob)
    try:
        _bounded(lambda: read_wav(path))
    except BadInputError as exc:
        _check_refusal(exc, AudioFileError)


# -- the tests: default budget, and the large one in the slow job --------------------------------

SCENE_EXAMPLES = (
    {"objects": [{"category": "banana", "position": [10**400, 0.0]}]},  # OverflowError once
    {"objects": [{"category": "banana", "position": [0.4, 0.0]}], "events": [{"at_question": 1, "remove": 31}]},
)
TREE_EXAMPLES = ("format: clarify-bt-tree/1\nroot: &r {type: sequence, children: [*r]}\n",)
ACTION_EXAMPLES = (  # found by the slow run: a key with a line break made a two-line message
    {**ACTION, "vec_pos": {**ACTION["vec_pos"], "\n": None}},
    "\x1f",  # found by the slow run: a control character made PyYAML's reader raise outside the guard (exit 3)
)
WAV_EXAMPLES = (
    (FILES / "wav_zero_channels.wav").read_bytes(),  # ZeroDivisionError once
    (FILES / "wav_rate_1hz.wav").read_bytes(),  # 2.4 GiB once
    # found by the slow run: a RIFF size of 0 before valid chunks made scipy raise UnboundLocalError
    b"RIFF\x00\x00\x00\x00WAVEfmt \x10\x00\x00\x00\x01\x00\x01\x00@\x1f\x00\x00@\x1f\x00\x00\x01\x00\x08\x00"
    b"data\x01\x00\x00\x00\x00",
)


def _all_properties(budget: int, tmp: Path) -> None:
    _fuzz("scene documents", st.one_of(mutated(SCENE), values), check_scene_document, budget, SCENE_EXAMPLES)
    _fuzz("scene texts", yaml_texts(SCENE), lambda t: check_scene_text(t, tmp), budget)
    _fuzz("tree texts", st.one_of(yaml_texts(TREE), st.builds(lambda d: yaml.safe_dump(d), mutated(TREE))),
          lambda t: check_tree_text(t, tmp), budget, TREE_EXAMPLES)
    _fuzz("demonstration files", st.one_of(mutated(ACTION), yaml_texts(ACTION)), lambda d: check_action(d, tmp),
          budget, ACTION_EXAMPLES)
    _fuzz("answers files", st.lists(st.one_of(st.text(max_size=60), st.sampled_from(
        ["yes", "no", "a.wav", "/dev/zero.wav", "../x.WAV", "#c", "", " " * 300, "/nonexistent/b.wav"])), max_size=8),
        lambda lines: check_answers(lines, tmp), budget)
    _fuzz("WAV headers", wav_files(), lambda b: check_wav(b, tmp), budget, WAV_EXAMPLES)


def test_parsers_hold_the_contract_on_generated_inputs(tmp_path: Path) -> None:
    _all_properties(FAST, tmp_path)
    print("\nfuzzed inputs (default budget):", dict(RAN), "total", sum(RAN.values()))


@pytest.mark.slow
def test_parsers_hold_the_contract_on_many_generated_inputs(tmp_path: Path) -> None:
    _all_properties(SLOW, tmp_path)
    print("\nfuzzed inputs (slow budget):", dict(RAN), "total", sum(RAN.values()))


def _cli(argv: list[str], cwd: Path) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    return subprocess.run([sys.executable, "-m", "agent.cli", *argv], capture_output=True, text=True, timeout=120,
                          env=env, cwd=cwd)


def _cli_contract(blob: bytes, tmp: Path) -> None:
    (tmp / "in.yaml").write_bytes(blob)
    # A tree that needs a carrot: a scene that passes every check still stops (exit 2) before a run.
    (tmp / "carrot.yaml").write_text((FILES / "tree.yaml").read_text().replace("banana", "carrot"))
    for argv in (["export", "in.yaml", "--format", "paper"],
                 ["run", "--tree", "carrot.yaml", "--scene", "in.yaml"]):
        proc = _cli(argv, tmp)
        assert proc.returncode in (0, 1, 2), (argv, proc.returncode, proc.stderr[-500:])
        assert "Traceback" not in proc.stderr
        if proc.returncode == 2:
            assert len(proc.stderr.strip().splitlines()) == 1, proc.stderr


def _cli_inputs() -> st.SearchStrategy[bytes]:
    return st.one_of(st.binary(max_size=200), yaml_texts(TREE).map(str.encode), yaml_texts(SCENE).map(str.encode))


def test_the_command_line_holds_the_contract_on_a_few_generated_files(tmp_path: Path) -> None:
    run = settings(max_examples=2, deadline=None, database=None, derandomize=True,
                   suppress_health_check=list(HealthCheck))(given(_cli_inputs())(lambda b: _cli_contract(b, tmp_path)))
    run()


@pytest.mark.slow
def test_the_command_line_holds_the_contract_on_many_generated_files(tmp_path: Path) -> None:
    run = settings(max_examples=CLI_SLOW, deadline=None, database=None,
                   suppress_health_check=list(HealthCheck))(given(_cli_inputs())(lambda b: _cli_contract(b, tmp_path)))
    run()
