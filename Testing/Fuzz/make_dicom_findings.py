"""Writes the DICOM fuzz findings at test time (no DICOM file is committed to the repository).

    make_dicom_findings.py OUTDIR

Each is a 266-byte Part 10 file (explicit VR little endian, a 2x2 16-bit image) whose last element
has a length field claiming about 4 GiB, the structure of what `bench/fuzz.sh dicom` found
(Testing/Data/fuzz/README.md): padding-length-4gb.dcm (PixelPaddingValue, OW) and
string-length-4gb.dcm (WindowCenter written as UT). MedVis.Fuzz.Regression.DICOM reads each once.
"""
import os
import struct
import sys


def element(group, elem, vr, value, length=None):
    """One explicit-VR little-endian element; `length` overrides the length field."""
    size = len(value) if length is None else length
    head = struct.pack("<HH2s", group, elem, vr)
    if vr in (b"OB", b"OW", b"UT", b"SQ", b"UN"):
        return head + struct.pack("<HI", 0, size) + value
    return head + struct.pack("<H", size) + value


def image_header():
    meta = element(0x0002, 0x0001, b"OB", b"\x00\x01") + \
        element(0x0002, 0x0010, b"UI", b"1.2.840.10008.1.2.1\x00")
    group_length = element(0x0002, 0x0000, b"UL", struct.pack("<I", len(meta)))
    body = element(0x0020, 0x000E, b"UI", b"1.2.3.4\x00") + \
        element(0x0020, 0x0032, b"DS", b"0\\0\\0 ") + \
        element(0x0028, 0x0010, b"US", struct.pack("<H", 2)) + \
        element(0x0028, 0x0011, b"US", struct.pack("<H", 2)) + \
        element(0x0028, 0x0103, b"US", struct.pack("<H", 1))
    return bytes(128) + b"DICM" + group_length + meta + body


FINDINGS = {
    # PixelPaddingValue (OW) claiming 4163842050 bytes, 8 bytes present.
    "padding-length-4gb.dcm": element(0x0028, 0x0120, b"OW", bytes(8), length=4163842050),
    # WindowCenter as UT claiming 4271836369 bytes, "40\\400  " present.
    "string-length-4gb.dcm": element(0x0028, 0x1050, b"UT", b"40\\400  ", length=4271836369),
}


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_dicom_findings.py OUTDIR")
    os.makedirs(sys.argv[1], exist_ok=True)
    for name, last in FINDINGS.items():
        with open(os.path.join(sys.argv[1], name), "wb") as f:
            f.write(image_header() + last)
        print("wrote", name)


if __name__ == "__main__":
    main()
