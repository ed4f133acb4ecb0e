"""The bench's plot: success and questions per experiment and policy, drawn with matplotlib."""

from __future__ import annotations

from typing import Any

from core.errors import missing_dependency


def plot(rows: list[dict[str, Any]], path: str) -> None:
    """Success and questions per experiment and policy (user sim, analytic relations), noise 0 and 0.1."""
    import io

    try:
        import matplotlib
    except ImportError as exc:
        raise missing_dependency("matplotlib", "bench --plot") from exc

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from core.atomic_io import atomic_write_bytes

    chosen = [r for r in rows if r["user"] == "sim" and r["relations"] == "analytic"] or rows
    experiments = list(dict.fromkeys(r["experiment"] for r in chosen))
    series = list(dict.fromkeys((r["policy"], r["noise"]) for r in chosen))
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    width = 0.8 / max(1, len(series))
    for k, (policy, noise) in enumerate(series):
        xs, success, questions = [], [], []
        for i, e in enumerate(experiments):
            row = next((r for r in chosen if (r["experiment"], r["policy"], r["noise"]) == (e, policy, noise)), None)
            if row is not None:
                xs.append(i + (k - (len(series) - 1) / 2) * width)
                success.append(100 * row["success_rate"])
                questions.append(row["questions_mean"])
        label = f"{policy}, answer noise {noise:g}"
        top.bar(xs, success, width, label=label)
        bottom.bar(xs, questions, width, label=label)
    rounds = sorted({r["rounds"] for r in chosen})
    top.set_ylabel("success (%)")
    top.set_ylim(0, 105)
    top.set_title(f"clarify-bt bench: the paper's experiments over random scenes ({'/'.join(map(str, rounds))} rounds a bar)")
    top.legend(loc="lower left", fontsize=8)
    bottom.set_ylabel("questions per run (mean)")
    bottom.set_xlabel("experiment")
    bottom.set_xticks(range(len(experiments)), experiments)
    fig.tight_layout()
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=110)
    plt.close(fig)
    atomic_write_bytes(path, buffer.getvalue())
