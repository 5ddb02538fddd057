"""Writes the seed corpora of the fuzz tests at test time (never into the repository).

    make_fuzz_corpus.py dicom DATA_DIR OUT   real DICOM files from DATA_DIR (the shared series):
                                             whole, truncated, and with one tag's length corrupted
    make_fuzz_corpus.py volume OUT           the head phantom as .vti/.mha/.mhd/.nrrd/.nhdr in
                                             each encoding, truncated and with corrupted headers

Exit code 125 (the suite's "Skipped") when DATA_DIR or one of its series is missing. Each seed
of the volume corpus starts with the format byte bench/volume_fuzz.cxx expects (0 .vti, 1 .mha,
2 .nrrd, 3 .nhdr + detached data, 4 .mhd + detached data; the detached kinds carry the header's
length in 4 bytes, then the header, then the data file "data.raw").
"""
import gzip
import os
import shutil
import struct
import sys

SKIP = 125
SERIES = ["ct-wholebody-tcga-thca", "ct-chest-midrc-ricord-1a", "mr-brain-t1post-btp"]
LONG_VRS = {b"OB", b"OD", b"OF", b"OL", b"OV", b"OW", b"SQ", b"SV", b"UC", b"UN", b"UR", b"UT",
            b"UV"}
UNDEFINED = 0xFFFFFFFF


def dicom_elements(data):
    """(tag, length offset, length size, length) of the elements of an explicit VR little endian
    file with a defined length, top level and inside sequences and pixel data items."""
    found = []

    def walk(pos, end, stop_tag=None):
        while pos + 8 <= end:
            group, element = struct.unpack_from("<HH", data, pos)
            tag = (group, element)
            if group == 0xFFFE:  # item, item delimiter, sequence delimiter: tag + 4-byte length
                length = struct.unpack_from("<I", data, pos + 4)[0]
                if tag == stop_tag or tag in ((0xFFFE, 0xE0DD), (0xFFFE, 0xE00D)):
                    return pos + 8
                if length == UNDEFINED:
                    pos = walk(pos + 8, end, (0xFFFE, 0xE00D))
                    continue
                found.append((tag, pos + 4, 4, length))
                pos += 8 + length
                continue
            vr = data[pos + 4:pos + 6]
            if vr in LONG_VRS:
                length = struct.unpack_from("<I", data, pos + 8)[0]
                offset, size, value = pos + 8, 4, pos + 12
            else:
                length = struct.unpack_from("<H", data, pos + 6)[0]
                offset, size, value = pos + 6, 2, pos + 8
            if length == UNDEFINED:  # a sequence or encapsulated pixel data: items up to E0DD
                pos = walk(value, end, (0xFFFE, 0xE0DD))
                continue
            found.append((tag, offset, size, length))
            pos = value + length
        return pos

    if data[128:132] != b"DICM":
        return found
    walk(132, len(data))
    return found


def dicom_variants(data):
    """(name, bytes): the whole file, truncations, one length field corrupted at a time."""
    yield "whole", data
    elements = dicom_elements(data)
    pixel = [e for e in elements if e[0] == (0x7FE0, 0x0010)]
    cuts = {"preamble": 128, "magic": 134, "meta": 300, "quarter": len(data) // 4,
            "half": len(data) // 2, "last-byte": len(data) - 1}
    if pixel:
        cuts["pixel-tag"] = pixel[0][1] + pixel[0][2]
    for name, cut in sorted(cuts.items()):
        yield "truncated-" + name, data[:cut]
    wanted = [(0x0002, 0x0000), (0x0002, 0x0010), (0x0008, 0x0060), (0x0010, 0x0010),
              (0x0020, 0x000E), (0x0020, 0x0032), (0x0020, 0x0037), (0x0028, 0x0010),
              (0x0028, 0x0030), (0x0028, 0x0100), (0x0028, 0x1052), (0x7FE0, 0x0010),
              (0xFFFE, 0xE000)]
    done = set()
    for tag, offset, size, length in elements:
        if tag not in wanted or tag in done:
            continue
        done.add(tag)
        big = 0xFFFF if size == 2 else 0x7FFFFFF0
        for label, value in (("huge", big), ("plus-one", length + 1), ("zero", 0)):
            if value == length:
                continue
            corrupt = bytearray(data)
            struct.pack_into("<H" if size == 2 else "<I", corrupt, offset, value & (0xFFFF if size == 2 else 0xFFFFFFFF))
            yield "len-%04x%04x-%s" % (tag[0], tag[1], label), bytes(corrupt)


def make_dicom(data_dir, out):
    missing = [s for s in SERIES if not os.path.isdir(os.path.join(data_dir, s))]
    if missing:
        print("SKIPPED: real DICOM data missing: %s in %s" % (", ".join(missing), data_dir))
        return SKIP
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    count = 0
    for series in SERIES:
        folder = os.path.join(data_dir, series)
        files = sorted(f for f in os.listdir(folder) if f.lower().endswith(".dcm"))
        if not files:
            print("SKIPPED: no .dcm file in %s" % folder)
            return SKIP
        with open(os.path.join(folder, files[0]), "rb") as f:
            data = f.read()
        for name, variant in dicom_variants(data):
            with open(os.path.join(out, "%s-%s" % (series, name)), "wb") as f:
                f.write(variant)
            count += 1
    print("wrote %d DICOM seeds in %s" % (count, out))
    return 0


def make_volume(out):
    from vtkmodules.vtkIOImage import vtkMetaImageWriter
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from medvis import vtkMedVisHeadPhantomSource

    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    work = os.path.join(out, ".work")
    os.makedirs(work)
    # Small (fast to fuzz), not a cube, first axis > 9 (vtkNrrdReader takes <= 9 as components).
    phantom = vtkMedVisHeadPhantomSource()
    phantom.SetDimensions(12, 11, 10)
    phantom.SetSupersampling(1)
    phantom.Update()
    image = phantom.GetOutput()
    samples = vtk_to_numpy(image.GetPointData().GetScalars()).astype("<i2").tobytes()
    seeds = {}

    def read(name):
        with open(os.path.join(work, name), "rb") as f:
            return f.read()

    # One image with field data (a number and a string array): VTK reads those arrays too.
    from vtkmodules.vtkCommonCore import vtkShortArray, vtkStringArray
    from vtkmodules.vtkCommonDataModel import vtkImageData
    with_fields = vtkImageData()
    with_fields.ShallowCopy(image)
    numbers, names = vtkShortArray(), vtkStringArray()
    numbers.SetName("numbers")
    numbers.InsertNextValue(7)
    names.SetName("names")
    names.InsertNextValue("phantom")
    with_fields.GetFieldData().AddArray(numbers)
    with_fields.GetFieldData().AddArray(names)
    w = vtkXMLImageDataWriter()
    w.SetInputData(with_fields)
    w.SetFileName(os.path.join(work, "fields.vti"))
    w.SetEncodeAppendedData(False)
    assert w.Write() == 1
    seeds["vti-fields"] = b"\x00" + read("fields.vti")
    for name, mode, compress, encode in (("appended-raw", 2, False, False),
                                         ("appended-zlib", 2, True, False),
                                         ("appended-base64", 2, True, True),
                                         ("binary-zlib", 1, True, False),
                                         ("binary-raw", 1, False, False),
                                         ("ascii", 0, False, False)):
        w = vtkXMLImageDataWriter()
        w.SetInputData(image)
        w.SetFileName(os.path.join(work, name + ".vti"))
        w.SetDataMode(mode)
        w.SetEncodeAppendedData(encode)
        if not compress:
            w.SetCompressorTypeToNone()
        assert w.Write() == 1
        seeds["vti-" + name] = b"\x00" + read(name + ".vti")
    for name, compress in (("raw", False), ("zlib", True)):
        w = vtkMetaImageWriter()
        w.SetInputData(image)
        w.SetFileName(os.path.join(work, name + ".mha"))
        w.SetCompression(compress)
        w.Write()
        seeds["mha-" + name] = b"\x01" + read(name + ".mha")
    w = vtkMetaImageWriter()
    w.SetInputData(image)
    w.SetFileName(os.path.join(work, "detached.mhd"))
    w.SetRAWFileName(os.path.join(work, "data.raw"))
    w.SetCompression(False)
    w.Write()
    mhd = read("detached.mhd").replace(os.path.join(work, "data.raw").encode(), b"data.raw")
    mhd = mhd.replace(b"ElementDataFile = " + work.encode() + b"/data.raw", b"ElementDataFile = data.raw")

    def detached(kind, header, data):
        return bytes([kind]) + struct.pack("<I", len(header)) + header + data

    seeds["mhd-detached"] = detached(4, mhd, samples)
    nrrd = (b"NRRD0004\ntype: short\ndimension: 3\nsizes: 12 11 10\nendian: little\n"
            b"space: left-posterior-superior\n"
            b"space directions: (2,0,0) (0,2,0) (0,0,2)\nspace origin: (-10,-10,-10)\n")
    seeds["nrrd-raw"] = b"\x02" + nrrd + b"encoding: raw\n\n" + samples
    seeds["nrrd-gzip"] = b"\x02" + nrrd + b"encoding: gzip\n\n" + gzip.compress(samples, mtime=0)
    text = " ".join(str(v) for v in struct.unpack("<%dh" % (len(samples) // 2), samples)).encode()
    seeds["nrrd-ascii"] = b"\x02" + nrrd + b"encoding: ascii\n\n" + text + b"\n"
    seeds["nhdr-raw"] = detached(3, nrrd + b"encoding: raw\ndata file: data.raw\n", samples)
    seeds["nhdr-ascii"] = detached(3, nrrd + b"encoding: ascii\ndata file: data.raw\n", text)

    # Truncated and corrupted variants of each.
    variants = {}
    for name, seed in seeds.items():
        variants[name + "-truncated"] = seed[:len(seed) * 3 // 4]
    edits = {
        "vti-appended-raw": [(b'WholeExtent="0 11', b'WholeExtent="0 99'),
                             (b'Extent="0 11 0 10 0 9"', b'Extent="1 11 0 10 0 9"'),
                             (b'offset="0"', b'offset="9999"')],
        "vti-appended-zlib": [(b'format="appended"', b'format="appended" NumberOfComponents="9"'),
                              (b'header_type="UInt32"', b'header_type="UInt64"')],
        "mha-raw": [(b"DimSize = 12 11 10", b"DimSize = 12 11 100"),
                    (b"ElementType = MET_SHORT", b"ElementType = MET_DOUBLE"),
                    (b"ElementDataFile = LOCAL", b"ElementDataFile = data.raw")],
        "mha-zlib": [(b"CompressedDataSize = ", b"CompressedDataSize = 1")],
        "nrrd-raw": [(b"sizes: 12 11 10", b"sizes: 12 11 100"), (b"type: short", b"type: double"),
                     (b"dimension: 3", b"dimension: 4")],
        "nrrd-gzip": [(b"sizes: 12 11 10", b"sizes: 1200 11 10")],
    }
    for name, pairs in edits.items():
        for i, (old, new) in enumerate(pairs):
            assert old in seeds[name], (name, old)
            variants["%s-corrupt%d" % (name, i)] = seeds[name].replace(old, new, 1)
    # One byte of the binary size/compression header of the appended arrays.
    for name in ("vti-appended-raw", "vti-appended-zlib"):
        seed = seeds[name]
        start = seed.index(b"_", seed.index(b"<AppendedData")) + 1
        for byte in (0, 3, 7, 11):
            corrupt = bytearray(seed)
            corrupt[start + byte] ^= 0x40
            variants["%s-header%d" % (name, byte)] = bytes(corrupt)
    seeds.update(variants)
    shutil.rmtree(work)
    for name, seed in seeds.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(seed)
    print("wrote %d volume seeds in %s" % (len(seeds), out))
    return 0


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "dicom":
        return make_dicom(sys.argv[2], sys.argv[3])
    if len(sys.argv) == 3 and sys.argv[1] == "volume":
        return make_volume(sys.argv[2])
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
