"""Results files written atomically: a reader never sees a half-written table or figure."""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any


def write_file_atomic(path: Path, write: Callable[[str], None], suffix: str) -> Path:
    """Run ``write(tmp_path)`` on a temporary file (name ending in ``suffix``) beside ``path``,
    then rename it over ``path``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=suffix)
    os.close(fd)
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp's 0600 → an ordinary file's mode
        write(tmp)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path


def write_text_atomic(path: Path, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically."""

    def write(tmp: str) -> None:
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())

    return write_file_atomic(path, write, ".tmp")


def save_figure_atomic(fig: Any, path: Path, dpi: int = 120) -> Path:
    """Save a matplotlib figure to ``path`` (PNG) atomically and close it."""
    import matplotlib.pyplot as plt

    try:
        return write_file_atomic(path, lambda tmp: fig.savefig(tmp, dpi=dpi, format="png"),
                                 ".png")
    finally:
        plt.close(fig)


def write_folder_atomic(folder: Path, fill: Callable[[Path], list[Path]]) -> list[Path]:
    """Replace ``folder`` as one set: ``fill(tmp)`` writes every file into a fresh hidden
    folder beside it (and returns them), which then takes ``folder``'s place; files of an
    earlier run that this one did not write are gone with the old folder. Returns the files
    at their final paths. A failure leaves ``folder`` as it was."""
    folder = Path(folder)
    folder.parent.mkdir(parents=True, exist_ok=True)
    tmp = folder.with_name(f".{folder.name}.partial-{os.getpid()}")
    old = folder.with_name(f".{folder.name}.old-{os.getpid()}")
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir()
    try:
        written = fill(tmp)
        if folder.exists():
            os.rename(folder, old)
        os.rename(tmp, folder)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    shutil.rmtree(old, ignore_errors=True)
    return [folder / Path(p).relative_to(tmp) for p in written]
