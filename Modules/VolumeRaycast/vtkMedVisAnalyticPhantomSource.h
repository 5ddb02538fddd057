/**
 * @class   vtkMedVisAnalyticPhantomSource
 * @brief   Volumes of closed-form functions, with the exact value anywhere: the phantoms of
 *          accuracy tests.
 *
 * Produces a one-component `vtkImageData` sampling one of four functions of the world point p:
 * - `CONSTANT_BOX`: `Value` everywhere (default 1); the box is the volume's bounds.
 * - `LINEAR_RAMP`: `RampOffset + RampSlope * p[RampAxis]` (world coordinate along x, y or z;
 *   defaults 0.5, 0.5, x: 0 to 1 over the default volume).
 * - `SPHERE`: `Value * s(r)`, r = |p - Center|, with the radial profile s(r) = 1 for
 *   r <= R, 0.5 (1 + cos(pi (r - R) / W)) for R < r < R + W, 0 for r >= R + W
 *   (R = `SphereRadius`, default 0.5; W = `SphereShellWidth`, default 0.25; W = 0 gives a
 *   hard step). s is C1 (value and slope continuous), its second derivative jumps at R, R + W.
 * - `MARSCHNER_LOBB` (Marschner & Lobb, Vis '94), in the normalised frame
 *   q = (p - Center) / (PhysicalSize / 2), i.e. [-1, 1]^3 end sample to end sample:
 *   rho(q) = (1 - sin(pi z / 2) + alpha (1 + rho_r(sqrt(x^2 + y^2)))) / (2 (1 + alpha)),
 *   rho_r(r) = cos(2 pi f_M cos(pi r / 2)), f_M = `MarschnerLobbFrequency` (6),
 *   alpha = `MarschnerLobbAlpha` (0.25); values in [0, 1]. With the defaults (41^3 samples,
 *   PhysicalSize 2, Center 0) this is the paper's test signal on [-1, 1]^3.
 *
 * Geometry (the head phantom's convention): the samples span a box of `PhysicalSize` (per
 * axis) centred on `Center`, end sample to end sample: origin = Center - PhysicalSize / 2,
 * spacing = PhysicalSize / (Dimensions - 1). An axis of 1 sample puts it at Center, with
 * spacing PhysicalSize. Identity direction matrix. Defaults: 41^3 samples over [-1, 1]^3.
 *
 * Stored values: `OutputScalarType` VTK_FLOAT (default) or VTK_DOUBLE hold the function value;
 * VTK_UNSIGNED_CHAR and VTK_SHORT hold the quantised value
 * round(value * `ScalarScale`) clamped to the type's range (default scale 255: [0, 1] onto
 * 0..255). `EvaluateAt(p)` is the exact function, `EvaluateStoredAt(p)` the value the output
 * stores at a sample p (after float rounding or quantisation), bit for bit.
 *
 * Errors (vtkErrorMacro, no data produced): Dimensions below 1, PhysicalSize not positive,
 * ScalarScale not positive, an unsupported output type. Not provided: noise, other shapes,
 * several components, cell data, a rotated direction matrix.
 *
 * Cost: one function evaluation per sample (a few ns for the box and ramp, ~50 ns for
 * Marschner-Lobb), over threads with vtkSMPTools; 256^3 Marschner-Lobb takes well under a
 * second.
 */
#ifndef vtkMedVisAnalyticPhantomSource_h
#define vtkMedVisAnalyticPhantomSource_h

#include "vtkImageAlgorithm.h"
#include "vtkMedVisVolumeRaycastModule.h" // For export macro

class VTKMEDVISVOLUMERAYCAST_EXPORT vtkMedVisAnalyticPhantomSource : public vtkImageAlgorithm
{
public:
  static vtkMedVisAnalyticPhantomSource* New();
  vtkTypeMacro(vtkMedVisAnalyticPhantomSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The phantoms. */
  enum PhantomTypes
  {
    CONSTANT_BOX = 0,
    LINEAR_RAMP = 1,
    SPHERE = 2,
    MARSCHNER_LOBB = 3
  };

  ///@{
  /** Which function is sampled (default MARSCHNER_LOBB). */
  vtkSetClampMacro(Phantom, int, CONSTANT_BOX, MARSCHNER_LOBB);
  vtkGetMacro(Phantom, int);
  void SetPhantomToConstantBox() { this->SetPhantom(CONSTANT_BOX); }
  void SetPhantomToLinearRamp() { this->SetPhantom(LINEAR_RAMP); }
  void SetPhantomToSphere() { this->SetPhantom(SPHERE); }
  void SetPhantomToMarschnerLobb() { this->SetPhantom(MARSCHNER_LOBB); }
  const char* GetPhantomAsString();
  ///@}

  ///@{
  /** Number of samples along x, y, z (default 41^3). Each must be >= 1. */
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /** Extent of the box the samples span, per axis, in world units (default 2, 2, 2). */
  vtkSetVector3Macro(PhysicalSize, double);
  vtkGetVector3Macro(PhysicalSize, double);
  ///@}

  ///@{
  /** Centre of the box (and of the sphere) in world coordinates (default 0, 0, 0). */
  vtkSetVector3Macro(Center, double);
  vtkGetVector3Macro(Center, double);
  ///@}

  ///@{
  /** VTK_FLOAT (default), VTK_DOUBLE, VTK_UNSIGNED_CHAR or VTK_SHORT. */
  vtkSetMacro(OutputScalarType, int);
  vtkGetMacro(OutputScalarType, int);
  void SetOutputScalarTypeToFloat() { this->SetOutputScalarType(VTK_FLOAT); }
  void SetOutputScalarTypeToDouble() { this->SetOutputScalarType(VTK_DOUBLE); }
  void SetOutputScalarTypeToUnsignedChar() { this->SetOutputScalarType(VTK_UNSIGNED_CHAR); }
  void SetOutputScalarTypeToShort() { this->SetOutputScalarType(VTK_SHORT); }
  ///@}

  ///@{
  /** Integer outputs store round(value * ScalarScale), clamped (default 255; must be > 0). */
  vtkSetMacro(ScalarScale, double);
  vtkGetMacro(ScalarScale, double);
  ///@}

  ///@{
  /** The constant box's value and the sphere's value inside R (default 1). */
  vtkSetMacro(Value, double);
  vtkGetMacro(Value, double);
  ///@}

  ///@{
  /** The ramp a + b * p[axis]: a = RampOffset (0.5), b = RampSlope (0.5), axis 0..2 (0 = x). */
  vtkSetMacro(RampOffset, double);
  vtkGetMacro(RampOffset, double);
  vtkSetMacro(RampSlope, double);
  vtkGetMacro(RampSlope, double);
  vtkSetClampMacro(RampAxis, int, 0, 2);
  vtkGetMacro(RampAxis, int);
  ///@}

  ///@{
  /** The sphere's radius R (default 0.5) and shell width W (default 0.25), world units. */
  vtkSetClampMacro(SphereRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SphereRadius, double);
  vtkSetClampMacro(SphereShellWidth, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SphereShellWidth, double);
  ///@}

  ///@{
  /** Marschner-Lobb f_M (default 6) and alpha (default 0.25). */
  vtkSetMacro(MarschnerLobbFrequency, double);
  vtkGetMacro(MarschnerLobbFrequency, double);
  vtkSetMacro(MarschnerLobbAlpha, double);
  vtkGetMacro(MarschnerLobbAlpha, double);
  ///@}

  ///@{
  /** The exact value of the selected phantom at a world point (no rounding, no quantisation). */
  double EvaluateAt(double x, double y, double z) const;
  double EvaluateAt(const double p[3]) const { return this->EvaluateAt(p[0], p[1], p[2]); }
  ///@}

  ///@{
  /**
   * What the output stores for the world point: EvaluateAt rounded to float, or quantised for
   * integer types; for a sample point it equals the output's sample exactly.
   */
  double EvaluateStoredAt(double x, double y, double z) const;
  double EvaluateStoredAt(const double p[3]) const
  {
    return this->EvaluateStoredAt(p[0], p[1], p[2]);
  }
  ///@}

  /** Marschner-Lobb rho at a point of its normalised frame [-1, 1]^3 (formula in the doc). */
  static double EvaluateMarschnerLobb(
    double x, double y, double z, double frequency = 6.0, double alpha = 0.25);

  /** The sphere's radial profile s(r) for radius R and shell width W (formula in the doc). */
  static double EvaluateSphereProfile(double r, double radius, double shellWidth);

protected:
  vtkMedVisAnalyticPhantomSource();
  ~vtkMedVisAnalyticPhantomSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void ExecuteDataWithInformation(vtkDataObject* output, vtkInformation* outInfo) override;

  int Phantom;
  int Dimensions[3];
  double PhysicalSize[3];
  double Center[3];
  int OutputScalarType;
  double ScalarScale;
  double Value;
  double RampOffset;
  double RampSlope;
  int RampAxis;
  double SphereRadius;
  double SphereShellWidth;
  double MarschnerLobbFrequency;
  double MarschnerLobbAlpha;

private:
  vtkMedVisAnalyticPhantomSource(const vtkMedVisAnalyticPhantomSource&) = delete;
  void operator=(const vtkMedVisAnalyticPhantomSource&) = delete;
};

#endif
