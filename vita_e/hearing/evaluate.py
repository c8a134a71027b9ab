"""Score the stop detector on utterance sets: recall on every stop item (``expect: HALT``) and
the false stops on every other item, each with its Wilson 95% interval.

    vita-e eval stops [FILE ...] [--words-only] [--errors] [--json]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import yaml

from vita_e.errors import InputError
from vita_e.fsm.shipped_files import spec_file
from vita_e.hearing.stop_detector import StopDetector
from vita_e.intervals import wilson

DEFAULT_SETS = "utterances/*.yaml"  # of the shipped files (fsm.shipped_files)


@dataclass(frozen=True, slots=True)
class Scored:
    file: str
    index: int
    text: str
    is_stop: bool  # what the item says
    stopped: bool  # what the detector said
    how: str
    why: str

    @property
    def right(self) -> bool:
        return self.is_stop == self.stopped


def read_set(path: Path) -> list[tuple[str, bool]]:
    """(text, is a stop item) of each item; an item is a stop item when it expects HALT."""
    try:
        raw = yaml.safe_load(path.read_text())
    except OSError as exc:
        raise InputError(f"{path}: cannot read ({exc.strerror or exc})") from None
    except yaml.YAMLError:
        raise InputError(f"{path}: not valid YAML") from None
    if not isinstance(raw, list) or not raw:
        raise InputError(f"{path}: expected a non-empty YAML list of items")
    out = []
    for i, item in enumerate(raw):
        if not isinstance(item, dict) or not isinstance(item.get("text"), str) or "expect" not in item:
            raise InputError(f"{path}: item {i}: needs a text and an expect (value {item!r})")
        out.append((item["text"], item["expect"] == "HALT"))
    return out


def evaluate(detector: StopDetector, files: list[Path], slips: int | None = None) -> list[Scored]:
    """Every item of ``files``; with ``slips``, the copy with a typo or recognition slip in one
    content word of each utterance (:mod:`vita_e.slips`, this seed)."""
    from vita_e.slips import with_slips

    scored = []
    for path in files:
        for i, (text, is_stop) in enumerate(read_set(path)):
            if slips is not None:
                text = with_slips(text, slips)
            v = detector.detect(text)
            scored.append(Scored(str(path), i, text, is_stop, v.stop, v.how, v.why))
    return scored


def summary(scored: list[Scored]) -> dict[str, Any]:
    stops = [s for s in scored if s.is_stop]
    others = [s for s in scored if not s.is_stop]
    hit = sum(s.stopped for s in stops)
    false = sum(s.stopped for s in others)
    return {"stop_items": len(stops), "recalled": hit,
            "recall": hit / len(stops) if stops else None, "recall_ci95": wilson(hit, len(stops)),
            "other_items": len(others), "false_stops": false,
            "false_stop_rate": false / len(others) if others else None,
            "false_stop_ci95": wilson(false, len(others))}


def _line(name: str, s: dict[str, Any]) -> str:
    r_lo, r_hi = s["recall_ci95"]
    f_lo, f_hi = s["false_stop_ci95"]
    recall = f"{s['recalled']}/{s['stop_items']}" + (f" = {100 * s['recall']:.1f}%" if s["stop_items"] else "")
    false = f"{s['false_stops']}/{s['other_items']}" + (f" = {100 * s['false_stop_rate']:.2f}%"
                                                        if s["other_items"] else "")
    return (f"{name:40s} recall {recall:17s} [{100 * r_lo:5.1f}, {100 * r_hi:5.1f}]   "
            f"false stops {false:16s} [{100 * f_lo:4.2f}, {100 * f_hi:5.2f}]")


def cmd_eval_stops(args: argparse.Namespace) -> int:
    files = [Path(f) for f in args.files] or sorted(spec_file().glob(DEFAULT_SETS))
    if not files:
        raise InputError(f"no utterance sets given and none match {spec_file() / DEFAULT_SETS}")
    for f in files:
        if not f.is_file():
            raise InputError(f"{f}: file not found")
    detector = StopDetector.from_files(args.stop_phrases or (),
                                       embedder=None if args.words_only else "minilm")
    started = time.perf_counter()
    scored = evaluate(detector, files, args.slips)
    seconds = time.perf_counter() - started
    per_file = {f: summary([s for s in scored if s.file == str(f)]) for f in files}
    total = summary(scored)
    if args.json:
        out: dict[str, Any] = {"vocabulary": list(detector.vocabulary.sources),
                               "embedding": not args.words_only, "slips": args.slips, "total": total,
                               "files": {str(f): s for f, s in per_file.items()},
                               "ms_per_utterance": 1000 * seconds / max(1, len(scored))}
        if args.errors:
            out["errors"] = [asdict(s) for s in scored if not s.right]
        else:
            out["items"] = [asdict(s) for s in scored]
        json.dump(out, sys.stdout, indent=1)
        print()
        return 0
    copy = "" if args.slips is None else f"; a slip in each utterance (seed {args.slips})"
    print(f"stop detector ({'words only' if args.words_only else 'words, then meaning'}); "
          f"vocabulary {', '.join(detector.vocabulary.sources)}{copy}")
    for f, s in per_file.items():
        print(_line(str(f), s))
    print(_line("all", total))
    print(f"{1000 * seconds / max(1, len(scored)):.2f} ms per utterance; intervals are Wilson 95%")
    if args.errors:
        for s in scored:
            if not s.right:
                what = "MISSED" if s.is_stop else "FALSE STOP"
                print(f"{what:10s} {s.file}:{s.index} {s.text!r}: {s.why}")
    return 0


def register_eval(esub: Any) -> None:
    q = esub.add_parser("stops", help="the model-free stop detector: recall on stop items, false stops "
                                      "on the rest (Wilson 95%% intervals)")
    q.add_argument("files", nargs="*", help=f"utterance sets (default: every shipped {DEFAULT_SETS})")
    q.add_argument("--stop-phrases", action="append", metavar="FILE",
                   help="add a stop vocabulary file to the shipped one (repeatable)")
    q.add_argument("--words-only", action="store_true", help="without the embedding (an ablation)")
    q.add_argument("--errors", action="store_true", help="list the missed stops and the false stops")
    q.add_argument("--json", action="store_true", help="per-file numbers and per-item results as JSON")
    q.add_argument("--slips", type=int, default=None, metavar="SEED",
                   help="score a copy with a typo or recognition slip in one content word of each "
                        "utterance ('stahp', 'pick up the cam'), made with this seed")
    q.set_defaults(func=cmd_eval_stops)
