// Why MedVis.Fuzz.DICOM saw a leak on the VTK 9.5 leg only (bench/dcmtk_codec_leak.sh): registers
// DCMTK's RLE, JPEG and JPEG-LS decoders as vtkMedVisDICOMPixelDecoder does and exits, with
// ("cleanup") or without the reader's exit-time cleanup. Built with -fsanitize=address against a
// shared DCMTK (Debian's) and a static one (scripts/vtk95-sdk.sh); LeakSanitizer checks at exit.
#include "dcmtk/config/osconfig.h" // must come before any other DCMTK header
#include "dcmtk/dcmdata/dcrledrg.h"
#include "dcmtk/dcmjpeg/djdecode.h"
#include "dcmtk/dcmjpls/djdecode.h"

#include <cstdlib>
#include <cstring>

namespace
{
void CleanupCodecs() // the same calls, in the same order, as the reader's
{
  DJLSDecoderRegistration::cleanup();
  DJDecoderRegistration::cleanup();
  DcmRLEDecoderRegistration::cleanup();
}
}

int main(int argc, char** argv)
{
  DcmRLEDecoderRegistration::registerCodecs();
  DJDecoderRegistration::registerCodecs();
  DJLSDecoderRegistration::registerCodecs();
  if (argc > 1 && std::strcmp(argv[1], "cleanup") == 0)
  {
    std::atexit(&CleanupCodecs);
  }
  return 0;
}
