"""The speech channel: words leave the robot at a stated rate and can be cut.

Each ``Speak`` opens a stream; word ``i`` is out at ``start + (i + 1) / rate``.
``cut`` keeps exactly the words that were out before the cut. ``poll`` reports
streams that have finished so the runtime can tell the core. Optionally the
segments are rendered with espeak-ng into one WAV aligned with the run.
"""

from __future__ import annotations

import shutil
import subprocess
import tempfile
import wave
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from vita_e.errors import InputError


@dataclass
class SpeechSegment:
    """One stream as it was (or is being) spoken."""

    stream: int
    model: str
    turn: int
    text: str
    start: float
    words: tuple[str, ...]
    rate: float  # words per second
    cut_at: float | None = None
    finished_at: float | None = None

    @property
    def planned_end(self) -> float:
        return self.start + len(self.words) / self.rate

    def words_out(self, t: float) -> int:
        return min(len(self.words), int((t - self.start) * self.rate + 1e-9))

    @property
    def end(self) -> float:
        return self.cut_at if self.cut_at is not None else (self.finished_at or self.planned_end)

    @property
    def spoken(self) -> str:
        """Exactly the words out before the cut (all of them if it finished)."""
        n = self.words_out(self.cut_at) if self.cut_at is not None else len(self.words)
        return " ".join(self.words[:n])

    def to_dict(self) -> dict[str, object]:
        return {"stream": self.stream, "model": self.model, "turn": self.turn, "text": self.text,
                "start": round(self.start, 4), "end": round(self.end, 4),
                "cut": self.cut_at is not None, "spoken": self.spoken}


class SpeechChannel:
    """At most one stream plays; the core decides which (the channel just obeys)."""

    def __init__(self, words_per_second: float) -> None:
        if words_per_second <= 0:
            raise ValueError(f"speech words_per_second {words_per_second} must be > 0")
        self.rate = words_per_second
        self.segments: list[SpeechSegment] = []
        self._live: dict[int, SpeechSegment] = {}

    def speak(self, stream: int, model: str, turn: int, text: str, now: float) -> SpeechSegment:
        words = tuple(text.split())
        seg = SpeechSegment(stream, model, turn, text, now, words, self.rate)
        self.segments.append(seg)
        self._live[stream] = seg
        return seg

    def cut(self, stream: int, now: float) -> SpeechSegment | None:
        seg = self._live.pop(stream, None)
        if seg is not None:
            seg.cut_at = now
        return seg

    def poll(self, now: float) -> list[SpeechSegment]:
        """Streams whose last word is out by ``now`` (each reported once)."""
        done = [s for s in self._live.values() if s.planned_end <= now + 1e-9]
        for s in done:
            s.finished_at = s.planned_end
            del self._live[s.stream]
        return done

    @property
    def speaking(self) -> bool:
        return bool(self._live)


def espeak_available() -> bool:
    return shutil.which("espeak-ng") is not None


def synthesize(text: str, words_per_second: float = 2.5, sample_rate: int = 22050,
               exe: str | None = None) -> tuple[np.ndarray, int] | None:
    """``text`` spoken by espeak-ng as int16 mono samples at ``sample_rate``
    (None when espeak-ng is not installed)."""
    exe = exe or shutil.which("espeak-ng")
    if exe is None:
        return None
    with tempfile.TemporaryDirectory() as tmp:
        f = Path(tmp) / "speech.wav"
        subprocess.run([exe, "-s", str(int(words_per_second * 60)), "-w", str(f), text],
                       check=True, capture_output=True, timeout=30)
        with wave.open(str(f)) as w:
            rate = w.getframerate()
            pcm = np.frombuffer(w.readframes(w.getnframes()), dtype=np.int16)
    if rate != sample_rate:  # nearest-sample resampling is enough for a log
        idx = (np.arange(int(len(pcm) * sample_rate / rate)) * rate / sample_rate)
        pcm = pcm[idx.astype(int)]
    return pcm, sample_rate


def render_wav(segments: list[SpeechSegment], path: str | Path, duration: float,
               words_per_second: float, sample_rate: int = 22050) -> Path:
    """Render every segment with espeak-ng and place it at its start time in one WAV,
    truncated where it was cut. Raises InputError if espeak-ng is missing."""
    exe = shutil.which("espeak-ng")
    if exe is None:
        raise InputError(f"--audio {path}: espeak-ng is not installed "
                         "(Debian: apt-get install espeak-ng)")
    out = np.zeros(int((duration + 5.0) * sample_rate), dtype=np.int16)
    for seg in segments:
        if not seg.words:
            continue
        pcm = synthesize(seg.text, words_per_second, sample_rate, exe)[0]  # type: ignore[index]
        if seg.cut_at is not None:
            pcm = pcm[: max(0, int((seg.cut_at - seg.start) * sample_rate))]
        a = int(seg.start * sample_rate)
        n = min(len(pcm), len(out) - a)
        if n > 0:
            out[a:a + n] = pcm[:n]
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    with wave.open(str(p), "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(sample_rate)
        w.writeframes(out.tobytes())
    return p


__all__ = ["SpeechChannel", "SpeechSegment", "render_wav", "synthesize", "espeak_available"]
