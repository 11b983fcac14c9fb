"""Results files written atomically, into output folders that hold only their own files.

A reader never sees a half-written table or figure (:func:`write_file_atomic`), and an output
folder is written as one set (:meth:`OutputFolder.write`): built in a hidden ``.<name>.partial-
<pid>`` folder beside it, then renamed into place, with a manifest of what it holds
(:data:`MANIFEST`). A folder is claimed before any work (:func:`claim_folder`): one writer at a
time (an exclusive lock on ``.<name>.lock`` beside it, released by the kernel if the process
dies), replaced only if it is absent, empty or holds nothing but the files of its manifest;
files the tools did not write are never deleted. The claim also removes what a killed writer
of that name left behind.
"""

from __future__ import annotations

import errno
import io
import json
import logging
import os
import shutil
import tempfile
from collections.abc import Callable
from pathlib import Path
from types import TracebackType
from typing import Any

#: The manifest an output folder carries: the files the tools wrote there (relative paths).
MANIFEST = ".suspension-bench-manifest.json"

_log = logging.getLogger(__name__)


class OutputError(ValueError):
    """An output path the tools will not write as asked — files they did not write, another
    process writing it, a path that cannot be written — found before any work; the command
    line reports it as a usage error."""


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


def save_figure_atomic(fig: Any, path: Path, dpi: int = 120, colors: int | None = None
                       ) -> Path:
    """Save a matplotlib figure to ``path`` (PNG) atomically and close it; with ``colors``, as
    a palette PNG of that many colours (Pillow's quantiser: a line plot's few colours in a
    fraction of the bytes, for figures that ship in size-bounded folders)."""
    import matplotlib.pyplot as plt

    def save(tmp: str) -> None:
        if colors is None:
            fig.savefig(tmp, dpi=dpi, format="png")
            return
        from PIL import Image

        rendered = io.BytesIO()
        fig.savefig(rendered, dpi=dpi, format="png")
        rendered.seek(0)
        with Image.open(rendered) as image:
            image.convert("RGB").quantize(colors=colors).save(tmp, format="PNG", optimize=True)

    try:
        return write_file_atomic(path, save, ".png")
    finally:
        plt.close(fig)


def check_writable(path: Path | str, what: str, folder: bool) -> Path:
    """``path`` resolved, or ``OutputError`` (naming it as ``what``, e.g. ``"--json"``) when it
    cannot be written: a folder where a file is wanted (or the reverse), or a nearest existing
    ancestor that is not a writable folder."""
    path = Path(path).resolve()
    if path.exists() and path.is_dir() != folder:
        raise OutputError(f"{what}: {path} is a {'file' if folder else 'folder'}, not a "
                          f"{'folder' if folder else 'file'}")
    if path.exists() and not os.access(path, os.W_OK):
        raise OutputError(f"{what}: {path} is not writable")
    ancestor = path.parent
    while not ancestor.exists():
        ancestor = ancestor.parent
    if not ancestor.is_dir() or not os.access(ancestor, os.W_OK | os.X_OK):
        raise OutputError(f"{what}: cannot create or write {path} ({ancestor} is not a "
                          "writable folder)")
    return path


def _manifest(folder: Path) -> set[str]:
    """The files ``folder``'s manifest lists (none without a readable one)."""
    try:
        return set(json.loads((folder / MANIFEST).read_text(encoding="utf-8"))["files"])
    except (OSError, ValueError, KeyError, TypeError):
        return set()


def foreign_files(folder: Path, limit: int | None = None) -> list[Path]:
    """The files in ``folder`` (recursively) that its manifest does not list — all of them
    without a manifest — the first ``limit`` found if given (a big tree is not walked whole
    to refuse it). Empty for an absent folder."""
    folder = Path(folder)
    own, found = _manifest(folder), []
    for root, dirs, files in os.walk(folder):
        dirs.sort()  # the same files found first every time
        for name in sorted(files):
            path = Path(root) / name
            if name != MANIFEST and path.relative_to(folder).as_posix() not in own:
                found.append(path)
                if limit is not None and len(found) >= limit:
                    return sorted(found)
    return sorted(found)


class _Lock:
    """An exclusive, non-blocking ``flock`` on ``path`` (created if absent), released by the
    kernel when the holder dies; the holder removes the file when it releases it."""

    def __init__(self, path: Path) -> None:
        import fcntl  # POSIX; imported here so that the rest of the module works anywhere

        self.path = path
        while True:
            fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o666)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError as error:
                holder = os.pread(fd, 64, 0).decode(errors="replace").strip() or "unknown"
                os.close(fd)
                if error.errno in (errno.EAGAIN, errno.EACCES):
                    raise BlockingIOError(holder) from None
                raise
            try:  # the file a releasing holder removed meanwhile is not the lock: try again
                same = os.stat(path).st_ino == os.fstat(fd).st_ino
            except FileNotFoundError:
                same = False
            if same:
                break
            os.close(fd)
        os.ftruncate(fd, 0)
        os.pwrite(fd, str(os.getpid()).encode(), 0)
        self._fd: int | None = fd

    def release(self) -> None:
        if self._fd is not None:
            self.path.unlink(missing_ok=True)  # while still held: no one takes a removed file
            os.close(self._fd)
            self._fd = None


class OutputFolder:
    """An output folder claimed by this process (see :func:`claim_folder`); a context manager
    that releases the claim on exit."""

    def __init__(self, path: Path, force: bool, exclusive: bool, lock: _Lock) -> None:
        self.path, self.force, self.exclusive, self._lock = path, force, exclusive, lock
        self._partial = path.with_name(f".{path.name}.partial-{os.getpid()}")
        self._old = path.with_name(f".{path.name}.old-{os.getpid()}")

    def write(self, fill: Callable[[Path], list[Path]]) -> list[Path]:
        """Write the folder as one set: ``fill(tmp)`` writes every file into a fresh hidden
        folder beside it and returns them (the manifest lists every file there); then that
        folder takes the place of the old one (whose files were all the tools' own, or with
        ``exclusive`` and ``force``, a finished run), or, where the old folder holds files the
        tools did not write (``force``), each file moves in beside them and the files of the
        old manifest not written again are removed. Returns the files at their final paths.
        A failure leaves the folder as it was; so does an ``exclusive`` folder that was filled
        meanwhile, without ``force`` (``OutputError``: the new set is kept beside it as
        ``<name>.conflict-<pid>``)."""
        tmp, folder = self._partial, self.path
        shutil.rmtree(tmp, ignore_errors=True)
        tmp.mkdir(parents=True)
        try:
            written = fill(tmp)
            names = sorted(p.relative_to(tmp).as_posix() for p in tmp.rglob("*")
                           if not p.is_dir())  # everything there, listed or not
            write_text_atomic(tmp / MANIFEST, json.dumps({"files": names}, indent=1) + "\n")
            if folder.is_dir() and not self.exclusive and foreign_files(folder, limit=1):
                self._merge(names)
            elif self.exclusive and not self.force and _filled(folder):
                kept = folder.with_name(f"{folder.name}.conflict-{os.getpid()}")
                os.rename(tmp, kept)  # someone outside the claim wrote it: keep both
                raise OutputError(f"{folder} appeared while this run was written, by a writer "
                                  f"that did not claim it; it is left as it is and this run "
                                  f"is kept in {kept}")
            else:
                if folder.exists():
                    os.rename(folder, self._old)
                os.rename(tmp, folder)
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
        shutil.rmtree(self._old, ignore_errors=True)
        return [folder / Path(p).relative_to(tmp) for p in written]

    def _merge(self, names: list[str]) -> None:
        """Move the new files of ``self._partial`` into the folder, beside files the tools did
        not write; the old manifest's files not written again go, the manifest last."""
        folder, tmp = self.path, self._partial
        stale = _manifest(folder) - set(names)
        for name in names:
            (folder / name).parent.mkdir(parents=True, exist_ok=True)
            os.replace(tmp / name, folder / name)
        for name in stale:
            if (folder / name).is_file():
                (folder / name).unlink()
        os.replace(tmp / MANIFEST, folder / MANIFEST)
        shutil.rmtree(tmp, ignore_errors=True)

    def release(self) -> None:
        self._lock.release()

    def __enter__(self) -> OutputFolder:
        return self

    def __exit__(self, kind: type[BaseException] | None, value: BaseException | None,
                 traceback: TracebackType | None) -> None:
        self.release()


def claim_folder(folder: Path | str, *, force: bool = False, exclusive: bool = False,
                 what: str = "--out") -> OutputFolder:
    """Claim ``folder`` for writing before any work, or raise :class:`OutputError` (naming it
    as ``what``).

    Refused: a path that cannot be written (:func:`check_writable`); a folder another process
    has claimed (one writer at a time); a folder holding files the tools did not write
    (:func:`foreign_files`) unless ``force`` (they are then kept); with ``exclusive``, a
    folder that exists and is not empty (a finished run) unless ``force`` (it is then replaced
    whole). Leftovers of a killed writer of this name are removed (logged): hidden partial
    folders, and an old set moved aside but not yet replaced, which is put back."""
    path = check_writable(folder, what, folder=True)
    if path == path.parent:
        raise OutputError(f"{what}: the root folder {path} cannot be an output folder")
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        lock = _Lock(path.with_name(f".{path.name}.lock"))
    except BlockingIOError as error:
        raise OutputError(f"{what}: {path} is being written by another process (pid "
                          f"{error}); wait for it to finish or choose another folder") from None
    try:
        _clear_leftovers(path)
        if exclusive and _filled(path) and not force:
            raise OutputError(f"{what}: {path} holds a finished run: pass --force "
                              "(force=True) to replace it")
        foreign = [] if exclusive or force else foreign_files(path, limit=6)
        if foreign:
            shown = ", ".join(str(p.relative_to(path)) for p in foreign[:5])
            raise OutputError(f"{what}: {path} holds files the tools did not write ({shown}"
                              f"{', …' if len(foreign) > 5 else ''}); choose another folder, "
                              "or pass --force (force=True) to write there anyway (those "
                              "files are kept)")
    except BaseException:
        lock.release()
        raise
    return OutputFolder(path, force, exclusive, lock)


def _filled(path: Path) -> bool:
    """Whether ``path`` exists as anything but an empty folder."""
    return path.exists() and (not path.is_dir() or any(path.iterdir()))


def _clear_leftovers(path: Path) -> None:
    """Under the claim no live process writes ``path``: its hidden partial and old folders are
    a killed writer's. An old set whose replacement never arrived goes back in place."""
    for old in sorted(path.parent.glob(f".{path.name}.old-*")):
        if not path.exists():
            os.rename(old, path)
            _log.warning("restored %s from %s, left by an interrupted writer", path, old)
        else:
            shutil.rmtree(old, ignore_errors=True)
            _log.warning("removed %s, left by an interrupted writer", old)
    for partial in sorted(path.parent.glob(f".{path.name}.partial-*")):
        shutil.rmtree(partial, ignore_errors=True)
        _log.warning("removed %s, left by an interrupted writer", partial)


def write_folder_atomic(folder: Path, fill: Callable[[Path], list[Path]], *,
                        force: bool = False, exclusive: bool = False) -> list[Path]:
    """Claim ``folder`` (:func:`claim_folder`), write it as one set (:meth:`OutputFolder.write`)
    and release it. Returns the files at their final paths."""
    with claim_folder(folder, force=force, exclusive=exclusive) as out:
        return out.write(fill)
