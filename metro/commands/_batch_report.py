"""The written-up side of ``metro batch`` (not a command): the CSV tables, the statistics
lines, report.md and the trend plot. Module-level imports: the standard library only."""

from __future__ import annotations

from pathlib import Path
from typing import Any

__all__ = ["csv_text", "features", "markdown", "plot_trend", "stat_line"]


def features(part: dict[str, Any]) -> list[tuple[str, dict[str, Any]]]:
    """(feature label, its values) of one part row: the circle when it was evaluated (its
    values are the row's own), then each corner."""
    out = [(part["feature"], part)] if part.get("diameter_mm") is not None else []
    return out + [(c["feature"], c) for c in part.get("corners") or []]


def _fmt(v: Any, digits: int = 4) -> str:
    return "–" if v is None else f"{v:.{digits}f}" if isinstance(v, float) else str(v)


def csv_text(rows: list[dict[str, Any]], columns: tuple[str, ...]) -> str:
    import csv
    import io

    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=columns, lineterminator="\n", extrasaction="ignore")
    w.writeheader()
    for r in rows:
        w.writerow({k: ("" if r.get(k) is None else
                        ";".join(r[k]) if isinstance(r.get(k), list) else r.get(k))
                    for k in columns})
    return buf.getvalue()


def stat_line(s: dict[str, Any]) -> str:
    return (f"{s['feature']} {s['characteristic']} [{s['unit']}]: n {s['n']}, mean "
            f"{_fmt(s['mean'])}, σ {_fmt(s['std'])}, min {_fmt(s['min'])}, max {_fmt(s['max'])}"
            f", LSL {_fmt(s['lsl'])}, USL {_fmt(s['usl'])}, Cp {_fmt(s['cp'], 2)}, "
            f"Cpk {_fmt(s['cpk'], 2)}")


def markdown(doc: dict[str, Any], plot: str | None) -> str:
    lines = ["# Batch of measured parts", "", f"{doc['n_files']} file(s): {doc['n_ok']} in "
             f"tolerance, {doc['n_out_of_tolerance']} out of tolerance, {doc['n_failed']} "
             "failed.", "", "## Statistics across the parts", "", "σ: sample standard "
             "deviation (n − 1); Cp = (USL − LSL) / (6σ), Cpk = min(USL − μ, μ − LSL) / (3σ).", "",
             "| feature | characteristic | unit | n | mean | σ | min | max | nominal | LSL | "
             "USL | Cp | Cpk |", "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for s in doc["statistics"]:
        lines.append(f"| {s['feature']} | {s['characteristic']} | {s['unit']} | {s['n']} | "
                     + " | ".join(_fmt(s[k]) for k in ("mean", "std", "min", "max", "nominal",
                                                        "lsl", "usl"))
                     + f" | {_fmt(s['cp'], 2)} | {_fmt(s['cpk'], 2)} |")
    lines += ["", "## Parts", "",
              "| part | file | status | D [mm] | RONt [µm] | profile [µm] | centre [µm] | "
              "failed | error |", "|---|---|---|---:|---:|---:|---:|---|---|"]
    for p in doc["parts"]:
        lines.append(f"| {p['part']} | {Path(p['file']).name} | {p['status']} | "
                     f"{_fmt(p.get('diameter_mm'), 5)} | {_fmt(p.get('ront_um'), 2)} | "
                     f"{_fmt(p.get('profile_um'), 2)} | {_fmt(p.get('center_offset_um'), 2)} | "
                     f"{', '.join(p.get('failed_checks') or []) or '–'} | "
                     f"{p.get('error') or ''} |")
    if plot:
        lines += ["", "## Trend", "", f"![Trend of each characteristic over the parts]({plot})"]
    return "\n".join(lines) + "\n"


def plot_trend(doc: dict[str, Any]) -> Any:
    """One panel per statistics row: the value of each part in order, the mean and the limits."""
    import matplotlib.pyplot as plt

    stats = [s for s in doc["statistics"] if s["n"] > 0]
    fig, axes = plt.subplots(max(len(stats), 1), 1, figsize=(8, 2.4 * max(len(stats), 1)),
                             squeeze=False, constrained_layout=True)
    names = [p["part"] for p in doc["parts"]]
    for ax, s in zip(axes[:, 0], stats, strict=False):
        pts = [(i, v[s["characteristic"]]) for i, p in enumerate(doc["parts"])
               if p["status"] != "failed" for f, v in features(p)
               if f == s["feature"] and v.get(s["characteristic"]) is not None]
        ax.plot(*zip(*pts, strict=True), "o-", label=s["characteristic"])
        ax.axhline(s["mean"], color="k", lw=0.8, ls=":", label="mean")
        for lim, name in ((s["lsl"], "LSL"), (s["usl"], "USL")):
            if lim is not None:
                ax.axhline(lim, color="r", lw=1, ls="--", label=name)
        ax.set(ylabel=f"{s['characteristic']} [{s['unit']}]", xticks=range(len(names)))
        ax.set_title(f"{s['feature']}: {s['characteristic']}", fontsize=9)
        ax.legend(fontsize=7, loc="best")
        ax.set_xticklabels(names, rotation=45, ha="right", fontsize=7)
    axes[-1, 0].set_xlabel("part")
    return fig
