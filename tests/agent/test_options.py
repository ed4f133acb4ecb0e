"""Numeric options (agent/commands/options.py): each interval's ends, open or closed, and its one-line message."""

from __future__ import annotations

import argparse

import pytest

from agent.commands import options


@pytest.mark.parametrize(("parse", "accepted", "refused", "message"), [
    (options.tick_hz, ["0.01", "50"], ["0.009", "50.1", "nan"], "expected ticks per second in [0.01, 50], got"),
    (options.seconds, ["1e-9", "3600"], ["0", "3600.1", "inf"], "expected seconds in (0, 3600], got"),
    (options.rate_hz, ["100"], ["0", "100.1"], "expected a rate in (0, 100] Hz, got"),
    (options.duration_s, ["86400"], ["0", "86401"], "expected seconds in (0, 86400], got"),
    (options.seed, ["0", "4294967295"], ["-1", "4294967296"], "expected a seed in [0, 2**32), got"),
    (options.probability_below(0.5), ["0", "0.4999"], ["0.5", "-0.1"], "expected a probability in [0, 0.5), got"),
    (options.count(1_000_000), ["1", "1000000"], ["0", "1000001"], "expected a count in [1, 1000000], got"),
    (options.fraction, ["0", "1"], ["1.01"], "expected a number in [0, 1], got"),
    (options.eps_m, ["1"], ["0"], "expected metres in (0, 1], got"),
    (options.rate_wpm, ["40", "600"], ["39", "601"], "expected words per minute in [40, 600], got"),
])
def test_each_interval_keeps_its_ends_and_says_so(parse, accepted, refused, message) -> None:
    for text in accepted:
        parse(text)
    for text in refused:
        with pytest.raises(argparse.ArgumentTypeError) as info:
            parse(text)
        error = str(info.value)
        assert error.startswith(message) or "finite" in error, error


def test_a_value_that_is_not_a_number_is_named() -> None:
    with pytest.raises(argparse.ArgumentTypeError, match="expected an integer, got 'one'"):
        options.seed("one")
    with pytest.raises(argparse.ArgumentTypeError, match="expected a finite number, got 'nan'"):
        options.seconds("nan")


def test_a_window_size_is_width_x_height_in_pixels() -> None:
    assert options.window_size("640x480") == (640, 480) and options.window_size("160X4096") == (160, 4096)
    for text, message in [("640", "expected WIDTHxHEIGHT in pixels (640x480), got '640'"),
                          ("640x480x2", "expected WIDTHxHEIGHT"), ("159x480", "expected pixels in [160, 4096], got '159'"),
                          ("640x5000", "expected pixels in [160, 4096], got '5000'"), ("axb", "expected an integer, got 'a'")]:
        with pytest.raises(argparse.ArgumentTypeError, match=message.replace("(", r"\(").replace(")", r"\)")
                           .replace("[", r"\[").replace("]", r"\]")):
            options.window_size(text)


def _dialogue_actions(parser: argparse.ArgumentParser) -> dict[str, argparse.Action]:
    return {a.dest: a for a in parser._actions if a.dest in ("relations", "risk", "tries", "user_noise")}


def test_run_and_ros_agent_take_the_same_dialogue_options() -> None:
    """``ros agent`` runs the same dialogue as ``run``: the same options, parsed alike, set the same settings."""
    from agent.cli import build_parser
    from agent.disambiguation.models import RELATION_KINDS

    top = build_parser()
    commands = next(a for a in top._actions if isinstance(a, argparse._SubParsersAction)).choices
    roles = next(a for a in commands["ros"]._actions if isinstance(a, argparse._SubParsersAction)).choices
    run, agent = _dialogue_actions(commands["run"]), _dialogue_actions(roles["agent"])
    assert set(run) == set(agent) == {"relations", "risk", "tries", "user_noise"}
    for dest in run:
        assert (run[dest].type, run[dest].choices, run[dest].default) == (agent[dest].type, agent[dest].choices,
                                                                          agent[dest].default), dest
    assert tuple(run["relations"].choices) == RELATION_KINDS
    args = top.parse_args(["ros", "agent", "--tree", "t.yaml", "--relations", "learned", "--risk", "0.01",
                           "--tries", "5", "--user-noise", "0.2"])
    assert options.dialogue_settings(args, channel="ros") == {"answer_error_rate": 0.2, "risk": 0.01,
                                                              "relations": "learned", "max_unclear": 4}
    with pytest.raises(SystemExit):
        top.parse_args(["ros", "agent", "--tree", "t.yaml", "--tries", "11"])
