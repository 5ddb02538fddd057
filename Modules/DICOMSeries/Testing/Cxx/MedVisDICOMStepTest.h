// Shared by the unit tests of the DICOM reader's steps (TestMedVisDICOM<Step>.cxx): a checker that
// counts what it checked, so that a test whose comparisons did not run fails instead of passing.
#ifndef MedVisDICOMStepTest_h
#define MedVisDICOMStepTest_h

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

namespace medvisdicom
{
struct StepChecker
{
  int Failures = 0;
  int Checks = 0;
  bool operator()(bool ok, const std::string& what)
  {
    ++this->Checks;
    if (!ok)
    {
      ++this->Failures;
      std::cerr << "CHECK FAILED: " << what << "\n";
    }
    return ok;
  }
  bool Near(double value, double expected, double tolerance, const std::string& what)
  {
    std::ostringstream s;
    s.precision(10);
    s << what << ": " << value << ", expected " << expected;
    return (*this)(std::abs(value - expected) <= tolerance, s.str());
  }
  // EXIT_FAILURE when a check failed or fewer than `minimum` checks ran.
  int Done(const char* test, int minimum)
  {
    if (this->Checks < minimum)
    {
      std::cerr << "CHECK FAILED: " << test << " ran " << this->Checks
                << " checks, expected at least " << minimum << "\n";
      ++this->Failures;
    }
    std::cout << test << ": " << this->Checks << " checks, " << this->Failures << " failed\n";
    return this->Failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
  }
};

inline bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}
}

#endif
