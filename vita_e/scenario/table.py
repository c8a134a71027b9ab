"""The paper-style success table and per-trial latency statistics."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from vita_e.scenario.runner import TrialResult

PAPER_COLUMNS = (("Speech Interruption", "voice_interruption"),
                 ("Task Switching", "action_switching"),
                 ("Emergency Stop", "emergency_stop"))


def _stats(values: Sequence[float]) -> dict[str, float]:
    a = np.asarray(values, dtype=float)
    return {"median": round(float(np.median(a)), 4), "p95": round(float(np.percentile(a, 95)), 4),
            "n": int(a.size)}


def summarise(results: Sequence[TrialResult]) -> dict[str, Any]:
    by_name: dict[str, list[TrialResult]] = {}
    for r in results:
        by_name.setdefault(r.scenario, []).append(r)
    out = []
    for name, rs in by_name.items():
        keys = sorted({k for r in rs for k in r.metrics})
        expectations: dict[str, list[int]] = {}
        for r in rs:
            for v in r.verdicts:
                if v.type in ("monitor", "fault", "timeline"):
                    continue
                key = v.type if v.after is None else f"{v.type}({v.after})"
                expectations.setdefault(key, [0, 0])
                expectations[key][0] += v.passed
                expectations[key][1] += 1
        out.append({
            "name": name, "kind": rs[0].kind, "trials": len(rs),
            "successes": sum(r.success for r in rs),
            "success_rate": round(sum(r.success for r in rs) / len(rs), 4),
            "metrics": {k: _stats([r.metrics[k] for r in rs if k in r.metrics]) for k in keys},
            "expectations": {k: f"{a}/{b}" for k, (a, b) in expectations.items()},
            "failures": sorted({f for r in rs for f in r.failures})[:10],
            **_hearing(rs),
        })
    return {"scenarios": out}


def _hearing(rs: Sequence[TrialResult]) -> dict[str, int]:
    """What the user said that came to nothing because a model was late (failed: declared
    hung; undecided: no decision recorded at all), and the core's slow warnings."""
    out = {"utterances": 0, "failed": 0, "undecided": 0, "slow_decisions": 0, "slow_chunks": 0}
    for r in rs:
        rec = r.record
        if rec is None:
            continue
        for inp in rec.inputs:
            if inp.kind == "utterance" and inp.uid is not None:
                out["utterances"] += 1
                decided = rec.decided(inp.uid)
                if decided is None:
                    out["undecided"] += 1
                elif decided.outcome == "failed":
                    out["failed"] += 1
        for warning in rec.slow:
            out["slow_decisions" if warning["what"] == "decision" else "slow_chunks"] += 1
    return out


def render_table(summary: dict[str, Any]) -> str:
    rows = summary["scenarios"]
    lines = [f"{'scenario':34} {'kind':20} {'success':>9}  rate    expectations met"]
    for s in rows:
        exp = ", ".join(f"{k} {v}" for k, v in s.get("expectations", {}).items())
        lines.append(f"{s['name']:34} {s['kind']:20} {s['successes']:>4}/{s['trials']:<4} "
                     f"{s['success_rate']:6.1%}  {exp}")
    lines.append("")
    lines.append("paper-style (Table: success rates on interactive tasks; whole trials)")
    for title, kind in PAPER_COLUMNS:
        ks = [s for s in rows if s["kind"] == kind]
        if ks:
            n, k = sum(s["trials"] for s in ks), sum(s["successes"] for s in ks)
            extra = ""
            if kind == "action_switching":  # the paper counts the switch; completion is ours
                sw = [v for s in ks for e, v in s.get("expectations", {}).items()
                      if e.startswith("switched")]
                a = sum(int(v.split("/")[0]) for v in sw)
                b = sum(int(v.split("/")[1]) for v in sw)
                if b:
                    extra = (f"   (switch executed: {a}/{b} = {a / b:.1%}; whole trial also "
                             "needs the new task completed with [END])")
            lines.append(f"  {title:22} {k}/{n} ({k / n:.1%}){extra}")
    conc = [s for s in rows if s["kind"] == "concurrency"]
    for s in conc:
        m = s["metrics"]
        if "voice_latency_s" in m:
            lines.append(f"  concurrency ({s['name']}): voice answer while acting median "
                         f"{m['voice_latency_s']['median'] * 1000:.0f} ms, p95 "
                         f"{m['voice_latency_s']['p95'] * 1000:.0f} ms; action kept moving in "
                         f"{m.get('action_progress', {}).get('median', 0):.0%} of the ticks")
    lines.append("")
    lines.append("per-trial latencies (median / p95, ms)")
    names = sorted({k for s in rows for k in s["metrics"] if k.endswith("_s")})
    for k in names:
        vals = [s["metrics"][k] for s in rows if k in s["metrics"]]
        med = np.median([v["median"] for v in vals]) * 1000
        p95 = max(v["p95"] for v in vals) * 1000
        lines.append(f"  {k:24} {med:8.0f} / {p95:8.0f}   ({sum(v['n'] for v in vals)} trials)")
    said = sum(s.get("utterances", 0) for s in rows)
    if said:
        lost = sum(s.get("failed", 0) for s in rows), sum(s.get("undecided", 0) for s in rows)
        slow = sum(s.get("slow_decisions", 0) for s in rows), sum(s.get("slow_chunks", 0) for s in rows)
        lines.append("")
        lines.append(f"utterances: {said}; decided 'failed' (a model declared hung): {lost[0]}; without "
                     f"a decision: {lost[1]}; slow warnings: {slow[0]} decisions, {slow[1]} chunks")
    fails = [(s["name"], f) for s in rows for f in s["failures"]]
    if fails:
        lines.append("")
        lines.append("why trials failed (distinct reasons)")
        for name, f in fails[:20]:
            lines.append(f"  {name}: {f}")
    return "\n".join(lines)


__all__ = ["summarise", "render_table"]
