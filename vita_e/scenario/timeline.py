"""A timeline picture in the style of the paper's Fig. 4: one lane per Model I/II voice
and action, the robot's motion and the user's input, on a shared time axis (PNG)."""

from __future__ import annotations

from pathlib import Path

from PIL import Image, ImageDraw, ImageFont

from vita_e.fsm import events as ev
from vita_e.runtime.record import RunRecord

LANES = ("User", "Model I voice", "Model I action", "Model II voice", "Model II action",
         "Robot motion")
COLOURS = {"think": (200, 200, 230), "voice": (70, 130, 200), "cut": (200, 60, 60),
           "act": (90, 170, 90), "retract": (230, 160, 60), "motion": (60, 60, 60),
           "stop": (200, 30, 30), "user": (120, 60, 160), "estop": (220, 0, 0)}


def _spans(rec: RunRecord) -> dict[str, list[tuple[float, float, str, str]]]:
    """lane -> [(t0, t1, colour key, label)]."""
    lanes: dict[str, list[tuple[float, float, str, str]]] = {k: [] for k in LANES}
    end = rec.ticks[-1].t + rec.period if rec.ticks else 0.0
    starts: dict[int, tuple[str, float]] = {}
    for c in rec.commands:
        x = c.item
        if isinstance(x, ev.StartInference):
            starts[x.turn] = (x.model, c.t)
        elif isinstance(x, ev.Decided) and x.turn in starts:
            model, t0 = starts.pop(x.turn)
            lanes[f"Model {model} voice"].append((t0, max(c.t, t0 + rec.period), "think", ""))
    for s in rec.speech:
        lanes[f"Model {s.model} voice"].append(
            (s.start, s.end, "cut" if s.cut_at is not None else "voice", s.spoken or s.text))
    loop_end: dict[int, float] = {}
    for c in rec.commands:
        if isinstance(c.item, ev.CancelActionLoop):
            loop_end.setdefault(c.item.epoch, c.t)
    for epoch, (model, task, t0) in rec.loops.items():
        lanes[f"Model {model} action"].append((t0, loop_end.get(epoch, end), "act", task))
    done = [s.t for s in rec.events if isinstance(s.item, ev.RetractionDone)]
    for c in rec.commands:
        if isinstance(c.item, ev.Retract):
            t1 = next((t for t in done if t >= c.t), end)
            lanes["Robot motion"].append((c.t, t1, "retract", "retract"))
    for c in rec.commands:
        if isinstance(c.item, ev.Halt):
            lanes["Robot motion"].append((c.t, c.t + rec.period, "stop", f"stop cat {c.item.category}"))
    for i in rec.inputs:
        if i.kind == "stop_heard":  # drawn with the stop it causes, not as something said
            continue
        lanes["User"].append((i.t, i.t + rec.period, "estop" if i.kind == "estop" else "user",
                              i.text if i.kind == "utterance" else i.kind.replace("_", " ")))
    return lanes


def draw_timeline(rec: RunRecord, path: str | Path, title: str = "", width: int = 1400) -> Path:
    lanes = _spans(rec)
    end = max([rec.ticks[-1].t + rec.period if rec.ticks else 1.0]
              + [t1 for v in lanes.values() for _, t1, _, _ in v])
    left, top, lane_h = 150, 40, 56
    height = top + lane_h * len(LANES) + 40
    img = Image.new("RGB", (width, height), "white")
    d = ImageDraw.Draw(img)
    font = ImageFont.load_default()
    scale = (width - left - 20) / max(end, 1e-3)

    def x(t: float) -> float:
        return left + t * scale

    d.text((10, 10), title, fill="black", font=font)
    for k, name in enumerate(LANES):
        y0 = top + k * lane_h
        d.line([(left, y0 + lane_h), (width - 20, y0 + lane_h)], fill=(220, 220, 220))
        d.text((10, y0 + lane_h / 2 - 6), name, fill="black", font=font)
        if name == "Robot motion":
            peak = max((s.speed for s in rec.ticks), default=1.0) or 1.0
            for s in rec.ticks:
                h = (lane_h - 14) * min(1.0, s.speed / peak)
                d.rectangle([x(s.t), y0 + lane_h - 4 - h, x(s.t + rec.period), y0 + lane_h - 4],
                            fill=COLOURS["motion"])
        for i, (t0, t1, colour, label) in enumerate(lanes[name]):
            band = (y0 + 8, y0 + 30) if name != "Robot motion" else (y0 + 2, y0 + 14)
            d.rectangle([x(t0), band[0], max(x(t1), x(t0) + 2), band[1]], fill=COLOURS[colour])
            if label:
                ty = band[1] + 2 + (i % 2) * 11 if name != "Robot motion" else band[0]
                d.text((x(t0) + 2, ty), label[:60], fill="black", font=font)
    axis_y = top + lane_h * len(LANES) + 6
    step = 1.0 if end <= 30 else 5.0
    t = 0.0
    while t <= end + 1e-9:
        d.line([(x(t), top), (x(t), axis_y)], fill=(235, 235, 235))
        d.text((x(t) - 4, axis_y + 4), f"{t:g}s", fill="black", font=font)
        t += step
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    img.save(p)
    return p


__all__ = ["draw_timeline", "LANES"]
