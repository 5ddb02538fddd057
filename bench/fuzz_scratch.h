// Where a libFuzzer target of bench/ writes its input before a reader opens it: in memory where
// possible (/dev/shm; rewriting a file on ext4 flushes it to disk each time).
//
// Testing/Fuzz/run_fuzz.py names the place (MEDVIS_FUZZ_SCRATCH, one fixed-length name per work
// folder) so that a ctest campaign runs the same inputs on every run: a name with the process id
// in it changes the lengths of the paths, hence the sizes of allocations, hence heap addresses,
// which the targets' instrumented code compares (libFuzzer then learns different bytes). Without
// it (bench/fuzz.sh, a target run by hand) the name carries the process id, so that two runs never
// share a file.
#ifndef medvis_fuzz_scratch_h
#define medvis_fuzz_scratch_h

#include <cstdlib>
#include <string>
#include <unistd.h>

namespace medvis_fuzz
{
inline std::string ScratchPath(const char* stem)
{
  if (const char* named = std::getenv("MEDVIS_FUZZ_SCRATCH"))
  {
    if (*named)
    {
      return named;
    }
  }
  return std::string(access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") + "/" + stem + "-" +
    std::to_string(getpid());
}
}

#endif
