/**
 * @class   medvis::dicom::Scanner
 * @brief   The DICOM reader's first step: lists the input files, parses their headers and groups
 *          the images into series.
 *
 * What it does: ReadHeader() parses one file's header with DCMTK (pixel data stays on disk:
 * values over 4 KiB are not loaded) into a FileHeader: which kind of file it is, why it was
 * skipped, or its image attributes and one Frame per image plane (classic, classic multi-frame
 * and enhanced multi-frame files; corrupted length fields are removed before any value is read,
 * a truncated image stays in its series as Broken). Scan() does that for every file (in parallel
 * with vtkSMPTools when asked), counts and describes the skipped files, and groups the images by
 * SeriesInstanceUID, split further by what one vtkImageData cannot mix (matrix size,
 * orientation, modality), with a message per split UID.
 *
 * What it does not: choose a series, sort slices, measure spacing or tilt (SliceGeometry),
 * decode pixel data (PixelDecoder), or report anything itself: messages come back as text for
 * the caller (the reader's vtkWarningMacro/vtkErrorMacro) to emit, in order.
 *
 * Cost: one header parse per file (the pixel element's bytes are not read), one pass over the
 * headers to group them (quadratic in the number of groups, which is small).
 */
#ifndef vtkMedVisDICOMScanner_h
#define vtkMedVisDICOMScanner_h

#include "Private/vtkMedVisDICOMHeader.h"

#include <string>
#include <vector>

namespace medvis
{
namespace dicom
{
class Scanner
{
public:
  struct Result
  {
    std::vector<FileHeader> Headers; // one per input path, in input order
    std::vector<SeriesGroup> Series;
    int NumberOfSkippedFiles = 0;
    // Warnings (skipped files, split series) in the order they are to be reported.
    std::vector<std::string> Warnings;
    // Set when the scan cannot go on (no dictionary) or found no image at all.
    std::string Error;
  };

  /**
   * The files to scan: `fileNames` when not empty, else the regular files of `directory`
   * (sorted by name, so that ties are reproducible). `source` names the input for messages
   * ("3 given files", "directory 'x'"). Returns "" or why there is nothing to scan.
   */
  static std::string ListFiles(const std::vector<std::string>& fileNames, const char* directory,
    std::vector<std::string>& paths, std::string& source);

  /** Reads every header, reports the skipped files and groups the images. */
  static Result Scan(
    const std::vector<std::string>& paths, const std::string& source, bool parallel);

  /** One file's header (never throws; a file that is not DICOM comes back as NotDICOM). */
  static FileHeader ReadHeader(const std::string& path);

  /**
   * The Part 10 preamble ("DICM" at 128), or a raw little-endian dataset starting at group 0002
   * or 0008. Anything else is not given to DCMTK.
   */
  static bool LooksLikeDICOM(const std::string& path);

  /**
   * Groups the images of `headers` (other kinds are left out) by UID, matrix size, modality and
   * orientation; appends one warning per UID that had to be split.
   */
  static std::vector<SeriesGroup> Group(
    const std::vector<FileHeader>& headers, std::vector<std::string>& warnings);

  /**
   * The series to read: the largest group with SeriesInstanceUID `uid` (any UID when empty),
   * or, with no UID, group `index` when it is >= 0. -1 and `error` set when there is none.
   */
  static int Choose(
    const std::vector<SeriesGroup>& series, const std::string& uid, int index, std::string& error);
};
}
}

#endif
