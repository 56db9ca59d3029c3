"""Results written atomically: a file is either absent, the old one, or complete.

Each writer writes a temporary file beside the target and renames it over the target, so an
interrupted run never leaves a half-written report, CSV or figure behind.
"""

import contextlib
import csv
import io
import os
import tempfile
from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path


@contextlib.contextmanager
def _atomic_path(path: Path) -> Iterator[Path]:
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(handle)
    try:
        yield Path(temporary)
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)


def write_text(path: Path, text: str) -> Path:
    """Write ``text`` to ``path`` atomically; returns the path."""
    with _atomic_path(Path(path)) as temporary:
        temporary.write_text(text)
    return Path(path)


def write_csv(path: Path, header: Sequence[str], rows: Iterable[Sequence]) -> Path:
    """Write a CSV file with a header row atomically; returns the path."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(header)
    writer.writerows(rows)
    return write_text(path, buffer.getvalue())


def write_columns(path: Path, header: Sequence[str], columns: Sequence) -> Path:
    """Write a CSV file of equally long numeric columns (numpy arrays) atomically, each
    column formatted by one vectorised call (:mod:`.number_text`: floats with its
    significant digits, ``nan`` where not finite, booleans ``True``/``False``, as
    :func:`write_csv` writes them); returns the path."""
    from shimmy_drake.io.number_text import number_strings

    text = [number_strings(c, missing="nan", booleans=("False", "True")) for c in columns]
    lines = [",".join(header)] + list(map(",".join, zip(*text, strict=True)))
    return write_text(path, "\n".join(lines) + "\n")


def save_figure(figure, path: Path) -> Path:
    """Save a matplotlib figure atomically (format from the suffix); returns the path."""
    path = Path(path)
    with _atomic_path(path) as temporary:
        figure.savefig(temporary, format=path.suffix.lstrip("."), dpi=120, bbox_inches="tight")
    return path


def write_npz(path: Path, **arrays) -> Path:
    """Write numpy arrays to an ``.npz`` file atomically; returns the path."""
    import numpy as np

    path = Path(path)
    with _atomic_path(path) as temporary, open(temporary, "wb") as handle:
        np.savez(handle, **arrays)
    return path


def write_mat(path: Path, **arrays) -> Path:
    """Write arrays (numeric, or object arrays of strings as cell arrays) to a MATLAB
    ``.mat`` file atomically; returns the path."""
    from scipy.io import savemat

    path = Path(path)
    with _atomic_path(path) as temporary, open(temporary, "wb") as handle:
        savemat(handle, arrays)
    return path
