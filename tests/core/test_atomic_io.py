"""Atomic writes: the old file survives a failed write; new files get the usual permissions."""

from __future__ import annotations

import os
import stat

import pytest

from core.atomic_io import atomic_write_text


def test_replaces_the_file_and_leaves_no_temporary_behind(tmp_path):
    target = tmp_path / "tree.yaml"
    atomic_write_text(target, "old\n")
    atomic_write_text(target, "new\n")
    assert target.read_text() == "new\n"
    assert [p.name for p in tmp_path.iterdir()] == ["tree.yaml"]


def test_a_failed_write_keeps_the_old_content(tmp_path, monkeypatch):
    target = tmp_path / "tree.yaml"
    atomic_write_text(target, "learned\n")

    def broken_replace(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", broken_replace)
    with pytest.raises(OSError, match="disk full"):
        atomic_write_text(target, "half")
    assert target.read_text() == "learned\n"
    assert [p.name for p in tmp_path.iterdir()] == ["tree.yaml"]


def test_new_files_are_readable_by_others_like_a_plain_open(tmp_path):
    target = tmp_path / "report.json"
    atomic_write_text(target, "{}")
    plain = tmp_path / "plain.json"
    plain.write_text("{}")
    assert stat.S_IMODE(target.stat().st_mode) == stat.S_IMODE(plain.stat().st_mode)
