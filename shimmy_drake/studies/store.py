"""The result store of a study: one NPZ file per finished chunk, written atomically, in a
folder that also holds the study's signature.

A chunk file is either absent or complete (:func:`~shimmy_drake.io.output.write_npz`), so
an interrupted study resumes from the chunks on disk; the signature (a hash of the study
file, the system file and the tyre) refuses to resume another study's chunks. Only the
client writes: workers return their arrays, so a cluster needs no shared file system.
"""

import hashlib
import json
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from shimmy_drake.errors import ShimmyError
from shimmy_drake.io.output import write_npz, write_text

_SIGNATURE = "signature.json"


class ChunkStore:
    """The chunk files of one study in ``folder``."""

    def __init__(self, folder: Path, signature: str, count: int, *, resume: bool):
        self.folder, self.count = Path(folder), count
        marker = self.folder / _SIGNATURE
        if resume and marker.is_file():
            if json.loads(marker.read_text()).get("signature") != signature:
                raise ShimmyError(f"{self.folder}: chunks of another study (study, system "
                                  "or tyre changed); delete the folder or run without --resume")
        else:
            for old in self.folder.glob("chunk_*.npz"):
                old.unlink()
        write_text(marker, json.dumps({"signature": signature, "chunks": count}))

    def path(self, index: int) -> Path:
        return self.folder / f"chunk_{index:07d}.npz"

    def missing(self) -> list[int]:
        """Indices of the chunks not yet on disk."""
        return [i for i in range(self.count) if not self.path(i).is_file()]

    def write(self, index: int, arrays: dict[str, np.ndarray]) -> None:
        write_npz(self.path(index), **arrays)

    def read(self, index: int) -> dict[str, np.ndarray]:
        with np.load(self.path(index)) as data:
            return {name: data[name] for name in data.files}

    def chunks(self) -> Iterator[dict[str, np.ndarray]]:
        """Every chunk in order, one at a time (memory stays at one chunk)."""
        for index in range(self.count):
            yield self.read(index)

    def column(self, name: str) -> np.ndarray:
        """One result concatenated over all chunks (along the first axis)."""
        return np.concatenate([chunk[name] for chunk in self.chunks()])


def signature(*texts: str) -> str:
    """A hash of the texts that define a study's results."""
    digest = hashlib.sha256()
    for text in texts:
        digest.update(text.encode())
        digest.update(b"\0")
    return digest.hexdigest()
