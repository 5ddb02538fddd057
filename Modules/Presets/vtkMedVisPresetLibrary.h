/**
 * @class   vtkMedVisPresetLibrary
 * @brief   Named colour/opacity presets, defined relative to the window, read from JSON files.
 *
 * A preset (format: docs/PRESETS.md, files: Presets/*.json) gives its colour and opacity control
 * points in window units, t = 0 at level - width/2 and t = 1 at level + width/2, plus a default
 * window/level, a modality, a suggested blend mode, an interpolation, a
 * ScalarOpacityUnitDistance and optional colours/opacities for values below and above the window.
 *
 * Applying a preset builds a vtkColorTransferFunction and a vtkPiecewiseFunction whose range is
 * exactly the preset's default window: points with t outside [0, 1] shape the curves inside the
 * window (the curves are cut at its edges), and outside the window the functions keep their end
 * values (or the overrides). Because vtkMedVisRaycastMapper stretches the functions' own range
 * over its window at render time, a later mapper->SetWindowLevel(W, L) moves the whole preset with
 * the window and costs no table rebuild; Apply() does the same with a given window.
 *
 * Loading validates everything (JSON syntax, unknown or missing fields, types, increasing t,
 * colours and opacities in [0, 1], a positive width and unit distance): a bad file is reported
 * with vtkErrorMacro naming the file and the field, and none of its presets is kept. A preset
 * whose name (case-insensitive) is already known replaces the earlier one, so a user folder
 * loaded after the built-in presets overrides them.
 *
 * It does not do shading, gradient opacity or 2D transfer functions (the mapper has none yet).
 *
 * Cost: loading parses each file once (the built-in set is a few kilobytes); applying creates
 * two small function objects (the mapper then uploads its 4096-entry table once).
 */
#ifndef vtkMedVisPresetLibrary_h
#define vtkMedVisPresetLibrary_h

#include "vtkMedVisPresetsModule.h" // For export macro
#include "vtkObject.h"

#include <memory> // For std::unique_ptr

class vtkMedVisRaycastMapper;
class vtkVolumeProperty;

class VTKMEDVISPRESETS_EXPORT vtkMedVisPresetLibrary : public vtkObject
{
public:
  static vtkMedVisPresetLibrary* New();
  vtkTypeMacro(vtkMedVisPresetLibrary, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * LoadBuiltInPresets() loads the presets shipped with MedVis from the first folder found of:
   * $MEDVIS_PRESET_DIR (when set: an explicit choice wins), <library folder>/<relative path to
   * share/medvis/presets> (the install tree, relocatable), the source tree's Presets/ (compiled
   * in, for the build tree), <install prefix>/share/medvis/presets (compiled in). False with an
   * error when none exists or a file in it is bad (the good files are still loaded).
   * LoadFile() loads one .json file (one preset, or a collection); LoadDirectory() every *.json
   * file of a folder, in name order. Both return false when anything was rejected.
   */
  bool LoadBuiltInPresets();
  bool LoadFile(const char* path);
  bool LoadDirectory(const char* dir);
  /** The folder LoadBuiltInPresets() would read, or nullptr when none is found. */
  const char* GetBuiltInPresetDirectory();
  /** Forgets every preset. */
  void RemoveAllPresets();
  ///@}

  ///@{
  /** The presets known, in loading order. Out-of-range indices give nullptr. */
  int GetNumberOfPresets();
  const char* GetPresetName(int i);
  const char* GetPresetDescription(int i);
  /** "CT", "MR" or "any". */
  const char* GetPresetModality(int i);
  /** The file the preset was read from. */
  const char* GetPresetFileName(int i);
  /** Index of a preset by name (case-insensitive), -1 if unknown. */
  int FindPreset(const char* name);
  ///@}

  ///@{
  /** The preset's default window width and level (data units, HU for CT). False if unknown. */
  bool GetPresetWindowLevel(const char* name, double& window, double& level);
  /** The suggested blend mode, a vtkVolumeMapper::*_BLEND constant; -1 if unknown. */
  int GetPresetBlendMode(const char* name);
  ///@}

  /**
   * The preset to use for `modality` ("CT", "MR", ...; case-insensitive) and a blend mode
   * (vtkVolumeMapper constant) when the user named none: the first preset of that modality whose
   * "defaultFor" lists the mode, else the first of that modality with that suggested blend mode,
   * else the first of that modality, else the first "any" preset; nullptr when there is none.
   */
  const char* GetDefaultPresetName(const char* modality, int blendMode);

  /**
   * Gives `property` the preset's colour and opacity functions built over its default window,
   * its interpolation and its ScalarOpacityUnitDistance (component 0; new function objects, so
   * functions shared with other properties are not changed). False with an error for an unknown
   * name or a null property, and then the property is untouched.
   */
  bool ApplyToProperty(const char* name, vtkVolumeProperty* property);

  /**
   * ApplyToProperty(), then on `mapper`: the window (the preset's default, or `window`/`level`
   * when window > 0), the preset's blend mode, and its below/above-window overrides (those it does
   * not define are cleared). A negative or non-finite window or level is an error; on any error
   * neither the property nor the mapper is changed.
   */
  bool Apply(const char* name, vtkVolumeProperty* property, vtkMedVisRaycastMapper* mapper,
    double window = 0, double level = 0);

  /**
   * The blend mode constant for a name ("composite", "mip", "minip", "average", "additive";
   * case-insensitive), -1 for others; and the name for a constant (nullptr for others).
   */
  static int BlendModeFromString(const char* name);
  static const char* BlendModeToString(int blendMode);

protected:
  vtkMedVisPresetLibrary();
  ~vtkMedVisPresetLibrary() override;

private:
  vtkMedVisPresetLibrary(const vtkMedVisPresetLibrary&) = delete;
  void operator=(const vtkMedVisPresetLibrary&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
