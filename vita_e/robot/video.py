"""Write frames to a GIF (imageio + Pillow) or an MP4 (needs the imageio-ffmpeg package)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from vita_e.errors import InputError

SUFFIXES = (".gif", ".mp4")


def check_video_path(path: str | Path, flag: str = "--out") -> Path:
    p = Path(path)
    if p.suffix.lower() not in SUFFIXES:
        raise InputError(f"{flag} {p}: video must end in {' or '.join(SUFFIXES)}")
    if p.suffix.lower() == ".mp4":
        try:
            import imageio_ffmpeg  # noqa: F401
        except ImportError:
            raise InputError(f"{flag} {p}: MP4 needs the imageio-ffmpeg package "
                             "(pip install imageio-ffmpeg); use a .gif path instead") from None
    return p


def write_video(path: str | Path, frames: Sequence[np.ndarray], fps: float) -> Path:
    """Encode ``frames`` ((H, W, 3) uint8) at ``fps``; returns the path written."""
    import imageio.v2 as imageio

    p = check_video_path(path)
    if not frames:
        raise InputError(f"video {p}: no frames to write")
    p.parent.mkdir(parents=True, exist_ok=True)
    if p.suffix.lower() == ".gif":
        # GIF stores per-frame delays in 1/100 s
        imageio.mimsave(p, [np.asarray(f, dtype=np.uint8) for f in frames],
                        duration=1000.0 / fps, loop=0)
    else:
        imageio.mimsave(p, [np.asarray(f, dtype=np.uint8) for f in frames], fps=fps,
                        macro_block_size=1)
    return p
