"""The speech channel: timing at the stated rate, cuts keep exactly what was said."""

from __future__ import annotations

import wave

import pytest

from vita_e.errors import InputError
from vita_e.runtime.speech import SpeechChannel, espeak_available, render_wav


def test_words_come_out_at_the_stated_rate_and_a_cut_keeps_exactly_them() -> None:
    ch = SpeechChannel(words_per_second=2.0)
    seg = ch.speak(1, "I", 3, "one two three four five six", now=10.0)
    assert seg.planned_end == pytest.approx(13.0)
    assert ch.poll(12.9) == []
    assert ch.speaking
    ch.cut(1, 11.6)  # 1.6 s at 2 words/s: "one two three" are out, "four" is not
    assert seg.spoken == "one two three"
    assert not ch.speaking
    assert ch.poll(20.0) == []  # a cut stream never finishes


def test_a_stream_that_plays_out_is_reported_once_with_every_word() -> None:
    ch = SpeechChannel(words_per_second=2.5)
    seg = ch.speak(7, "II", 1, "done, the task is complete.", now=0.0)
    assert [s.stream for s in ch.poll(2.0)] == [7]
    assert ch.poll(3.0) == []
    assert seg.spoken == "done, the task is complete." and seg.cut_at is None


@pytest.mark.skipif(not espeak_available(), reason="espeak-ng (Debian package) not installed")
def test_wav_is_aligned_with_the_run_and_truncated_at_the_cut(tmp_path) -> None:
    ch = SpeechChannel(words_per_second=2.5)
    ch.speak(1, "I", 1, "hello there, I can see a red can on the table", now=0.5)
    ch.cut(1, 1.5)
    ch.speak(2, "II", 2, "stopping now", now=2.0)
    path = render_wav(ch.segments, tmp_path / "speech.wav", duration=4.0, words_per_second=2.5)
    with wave.open(str(path)) as w:
        import numpy as np

        rate = w.getframerate()
        pcm = np.frombuffer(w.readframes(w.getnframes()), dtype=np.int16)
    loud = np.abs(pcm.astype(int)) > 500
    assert not loud[: int(0.45 * rate)].any()  # silence before the first segment
    assert loud[int(0.5 * rate): int(1.5 * rate)].any()
    assert not loud[int(1.52 * rate): int(1.98 * rate)].any()  # cut at 1.5 s
    assert loud[int(2.0 * rate): int(3.5 * rate)].any()


def test_wav_without_espeak_is_a_clear_error(tmp_path, monkeypatch) -> None:
    monkeypatch.setattr("shutil.which", lambda name: None)
    with pytest.raises(InputError, match="espeak-ng is not installed"):
        render_wav([], tmp_path / "x.wav", 1.0, 2.5)
