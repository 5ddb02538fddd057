"""The volumes under the data folder, and the one rule for reaching them.

What it does: lists the DICOM series folders and the volume files (.vti, .mha, .mhd, .nrrd,
.nhdr, .nii, .nii.gz) under one root, each under an id that is its path relative to the root,
and resolves an id a page sends back into a real path, refusing anything that would leave the
root: absolute paths, `..`, and symbolic links (followed or not) that point outside it.
What it does not: read volumes (scene.py does) or trust the client's list: an id is checked
again when it is opened, so a page that sends its own ids cannot get past the root.
Cost: one walk of the tree (os.scandir, no file is opened except the 132 bytes of a DICOM
preamble per candidate file, and only until a folder has shown one DICOM file).
"""
import os
from pathlib import Path

VOLUME_SUFFIXES = (".vti", ".mha", ".mhd", ".nrrd", ".nhdr", ".nii", ".nii.gz")
MAX_DEPTH = 6


class CatalogError(ValueError):
    """An id that is not a volume under the data folder; the text is shown in the page."""


def _is_dicom_file(path):
    """DICOM Part 10 files carry 'DICM' after a 128-byte preamble."""
    try:
        with open(path, "rb") as f:
            head = f.read(132)
    except OSError:
        return False
    return len(head) == 132 and head[128:132] == b"DICM"


def _volume_kind(name):
    lower = name.lower()
    return "file" if lower.endswith(VOLUME_SUFFIXES) else None


class Catalog:
    def __init__(self, root):
        self.root = Path(root).resolve(strict=True)
        if not self.root.is_dir():
            raise NotADirectoryError(f"{root} is not a folder")
        self.entries = {}  # id -> {"id", "kind": "dicom"|"file", "title"}
        self.refresh()

    def refresh(self):
        entries = {}
        self._walk(self.root, 0, entries)
        self.entries = dict(sorted(entries.items()))
        return self.items()

    def _walk(self, folder, depth, entries):
        if depth > MAX_DEPTH:
            return
        try:
            children = sorted(os.scandir(folder), key=lambda e: e.name)
        except OSError:
            return
        has_dicom = False
        for child in children:
            if child.name.startswith("."):
                continue
            # Symbolic links are listed only when they stay inside the root (as resolve() checks).
            try:
                self._inside(Path(child.path))
            except CatalogError:
                continue
            if child.is_dir():
                self._walk(Path(child.path), depth + 1, entries)
            elif child.is_file():
                if _volume_kind(child.name):
                    rel = Path(child.path).relative_to(self.root).as_posix()
                    entries[rel] = {"id": rel, "kind": "file", "title": rel}
                elif not has_dicom and _is_dicom_file(child.path):
                    has_dicom = True
        if has_dicom and folder != self.root:
            rel = folder.relative_to(self.root).as_posix()
            entries[rel] = {"id": rel, "kind": "dicom", "title": rel + "/ (DICOM)"}

    def items(self):
        return list(self.entries.values())

    def _inside(self, path):
        real = Path(os.path.realpath(path))
        if real != self.root and self.root not in real.parents:
            raise CatalogError("outside the data folder")
        return real

    def resolve(self, item_id):
        """The real path and kind of `item_id`, or CatalogError with a message for the page."""
        if not isinstance(item_id, str) or not item_id.strip():
            raise CatalogError("no volume chosen")
        text = item_id.strip()
        shown = text if len(text) <= 80 else text[:77] + "..."
        if "\x00" in text:
            raise CatalogError(f"refused {shown!r}: not a valid id")
        candidate = Path(text)
        if candidate.is_absolute() or text.startswith("~"):
            raise CatalogError(f"refused {shown!r}: absolute paths are not allowed, "
                               "only ids of the data folder's list")
        if ".." in candidate.parts:
            raise CatalogError(f"refused {shown!r}: the path leaves the data folder")
        try:
            real = self._inside(self.root / candidate)
        except CatalogError:
            raise CatalogError(f"refused {shown!r}: it points outside the data folder") from None
        entry = self.entries.get(candidate.as_posix())
        if entry is None:
            # A volume added since the last listing is found again; anything else is unknown.
            self.refresh()
            entry = self.entries.get(candidate.as_posix())
        if entry is None or not real.exists():
            raise CatalogError(f"unknown volume id {shown!r}: not in the data folder's list")
        if entry["kind"] == "file":
            self._check_detached_data(real, shown)
        return real, entry["kind"]

    def dicom_files(self, folder):
        """The regular files of a DICOM folder that stay inside the root (a link out is left
        out, so the reader never opens it)."""
        files = []
        for child in sorted(os.scandir(folder), key=lambda e: e.name):
            if child.name.startswith("."):
                continue
            try:
                real = self._inside(Path(child.path))
            except CatalogError:
                continue
            if real.is_file():
                files.append(str(real))
        return files

    def _check_detached_data(self, header, shown):
        """MetaImage (.mhd) and NRRD (.nhdr) headers name their data file: it must be inside the
        root too. Lists and patterns of files are refused rather than checked one by one."""
        lower = header.name.lower()
        if lower.endswith(".mhd"):
            keys = ("elementdatafile",)
            sep = "="
        elif lower.endswith(".nhdr"):
            keys = ("data file", "datafile")
            sep = ":"
        else:
            return
        try:
            with open(header, "rb") as f:
                head = f.read(65536).decode("latin-1")
        except OSError as e:
            raise CatalogError(f"cannot read {shown!r}: {e.strerror}") from None
        for line in head.splitlines():
            key, found, value = line.partition(sep)
            if not found or key.strip().lower() not in keys:
                continue
            value = value.strip()
            if lower.endswith(".mhd") and value.upper() == "LOCAL":
                return
            if not value or value.upper().startswith("LIST") or "%" in value or " " in value:
                raise CatalogError(f"refused {shown!r}: its header names a list or pattern of "
                                   "data files, which the web viewer does not open")
            try:
                self._inside(header.parent / value)
            except CatalogError:
                raise CatalogError(f"refused {shown!r}: its data file {value!r} is outside the "
                                   "data folder") from None
            return
