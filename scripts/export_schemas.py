"""Write the JSON Schemas of the scene and tree formats into docs/ (from the pydantic models).

    python scripts/export_schemas.py          # rewrite docs/{scene,tree,report}.schema.json
    python scripts/export_schemas.py --check  # exit 1 if they are out of date (tests/test_schemas.py)

Editors use them: VS Code's YAML extension, for instance, with
``# yaml-language-server: $schema=docs/scene.schema.json`` at the top of a scene file.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def schemas() -> dict[str, str]:
    from agent.report import ReportFile
    from bt.tree_schema import TreeFile
    from core.validation import schema_of
    from sim.scene_schema import SceneFile

    docs = {
        "scene.schema.json": schema_of(SceneFile, "clarify-bt scene",
                                       "Objects on the table and where the person stands (metres, degrees, "
                                       "robot base frame); see README 'Run it in a scene'."),
        "tree.schema.json": schema_of(TreeFile, "clarify-bt tree",
                                      "A learned Behavior Tree as 'clarify-bt learn' saves it."),
        "report.schema.json": schema_of(ReportFile, "clarify-bt run report",
                                        "What 'clarify-bt run --report' writes (docs/design.md, 'File formats')."),
    }
    return {name: json.dumps(body, indent=2, sort_keys=True) + "\n" for name, body in docs.items()}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="only check that docs/ is up to date")
    args = parser.parse_args()
    stale = []
    for name, text in schemas().items():
        path = REPO / "docs" / name
        if path.exists() and path.read_text(encoding="utf-8") == text:
            continue
        stale.append(name)
        if not args.check:
            path.write_text(text, encoding="utf-8")
    if args.check and stale:
        print(f"out of date: {', '.join(stale)} (run python scripts/export_schemas.py)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
