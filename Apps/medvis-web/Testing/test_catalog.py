"""The data folder rule of medvis-web (catalog.py), without a browser: what is listed, what
an id resolves to, and what is refused (run by MedVis.Web.Browser with the browser tests)."""
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from medvis_web.catalog import Catalog, CatalogError  # noqa: E402

DICM = b"\0" * 128 + b"DICM" + b"\0" * 16


@pytest.fixture
def root(tmp_path):
    (tmp_path / "series").mkdir()
    (tmp_path / "series" / "1.dcm").write_bytes(DICM)
    (tmp_path / "series" / "2.dcm").write_bytes(DICM)
    (tmp_path / "series" / "evil.dcm").symlink_to("/etc/passwd")
    (tmp_path / "nested" / "deeper").mkdir(parents=True)
    (tmp_path / "nested" / "deeper" / "a.nii.gz").write_bytes(b"x")
    (tmp_path / "good.mhd").write_text("NDims = 3\nElementDataFile = good.raw\n")
    (tmp_path / "good.raw").write_bytes(b"\0" * 8)
    (tmp_path / "local.mha").write_text("NDims = 3\nElementDataFile = LOCAL\n")
    (tmp_path / "abs.mhd").write_text("NDims = 3\nElementDataFile = /etc/passwd\n")
    (tmp_path / "up.mhd").write_text("NDims = 3\nElementDataFile = ../../etc/passwd\n")
    (tmp_path / "list.mhd").write_text("NDims = 3\nElementDataFile = LIST\n")
    (tmp_path / "up.nhdr").write_text("NRRD0004\ndata file: ../../../etc/passwd\n")
    (tmp_path / "escape").symlink_to("/etc")
    (tmp_path / "escape.vti").symlink_to("/etc/passwd")
    (tmp_path / "inside.vti").symlink_to(tmp_path / "nested" / "deeper" / "a.nii.gz")
    return tmp_path


def test_listing(root):
    ids = {e["id"]: e["kind"] for e in Catalog(root).items()}
    assert ids == {"series": "dicom", "nested/deeper/a.nii.gz": "file", "good.mhd": "file",
                   "local.mha": "file", "abs.mhd": "file", "up.mhd": "file", "list.mhd": "file",
                   "up.nhdr": "file", "inside.vti": "file"}


def test_resolve_good(root):
    c = Catalog(root)
    assert c.resolve("series") == (root.resolve() / "series", "dicom")
    assert c.resolve("good.mhd")[1] == "file"
    assert c.resolve("local.mha")[1] == "file"
    assert c.resolve("nested/deeper/a.nii.gz")[1] == "file"
    assert c.resolve("inside.vti")[0] == (root / "nested" / "deeper" / "a.nii.gz").resolve()


@pytest.mark.parametrize("item_id,message", [
    ("../../etc", "leaves the data folder"),
    ("series/../../x", "leaves the data folder"),
    ("/etc/passwd", "absolute paths"),
    ("~/x", "absolute paths"),
    ("escape", "outside the data folder"),
    ("escape/passwd", "outside the data folder"),
    ("escape.vti", "outside the data folder"),
    ("abs.mhd", "data file '/etc/passwd' is outside"),
    ("up.mhd", "is outside the data folder"),
    ("up.nhdr", "is outside the data folder"),
    ("list.mhd", "list or pattern"),
    ("good.raw", "unknown volume id"),
    ("nope", "unknown volume id"),
    ("", "no volume chosen"),
    ("a\0b", "not a valid id"),
])
def test_refused(root, item_id, message):
    with pytest.raises(CatalogError, match=message):
        Catalog(root).resolve(item_id)


def test_dicom_files_leave_links_out(root):
    c = Catalog(root)
    files = c.dicom_files(root / "series")
    assert [Path(f).name for f in files] == ["1.dcm", "2.dcm"]
