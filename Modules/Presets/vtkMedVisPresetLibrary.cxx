#include "vtkMedVisPresetLibrary.h"

#include "vtkColorTransferFunction.h"
#include "vtkMedVisPresetPaths.h"
#include "vtkMedVisRaycastMapper.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include "vtk_jsoncpp.h"
#include "vtksys/Directory.hxx"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <dlfcn.h> // dladdr: where this library lives, to find the installed presets beside it
#define MEDVIS_HAVE_DLADDR 1
#endif

namespace
{
// One preset as read from its file, still in window units.
struct Preset
{
  std::string Name;
  std::string Description;
  std::string Modality; // "CT", "MR" or "any"
  std::string FileName;
  double Width = 1.0;
  double Level = 0.0;
  int BlendMode = vtkVolumeMapper::COMPOSITE_BLEND;
  std::vector<int> DefaultFor;
  int Interpolation = VTK_LINEAR_INTERPOLATION;
  int ColorSpace = VTK_CTF_RGB;
  double UnitDistance = 1.0;
  std::vector<std::array<double, 4>> Color;   // t, r, g, b
  std::vector<std::array<double, 2>> Opacity; // t, a
  bool HasBelowColor = false, HasAboveColor = false;
  bool HasBelowOpacity = false, HasAboveOpacity = false;
  double BelowColor[3] = { 0, 0, 0 }, AboveColor[3] = { 0, 0, 0 };
  double BelowOpacity = 0.0, AboveOpacity = 0.0;
};

std::string Lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// Files above this size are refused before parsing: a preset file is a few kilobytes.
constexpr std::streamoff MaximumFileSize = 4 << 20;

// Thrown by the validation helpers; caught per file, so one bad field rejects the whole file.
struct ParseError
{
  std::string Field;
  std::string Message;
};

[[noreturn]] void Fail(const std::string& field, const std::string& message)
{
  throw ParseError{ field, message };
}

std::string Join(const std::string& base, const std::string& key)
{
  return base.empty() ? key : base + "." + key;
}

std::string Index(const std::string& base, Json::ArrayIndex i)
{
  return base + "[" + std::to_string(i) + "]";
}

double Number(const Json::Value& value, const std::string& field)
{
  if (!value.isNumeric() || value.isBool())
  {
    Fail(field, "must be a number");
  }
  const double v = value.asDouble();
  if (!std::isfinite(v))
  {
    Fail(field, "must be finite");
  }
  return v;
}

double UnitNumber(const Json::Value& value, const std::string& field)
{
  const double v = Number(value, field);
  if (v < 0.0 || v > 1.0)
  {
    std::ostringstream msg;
    msg << "must be in [0, 1] (is " << v << ")";
    Fail(field, msg.str());
  }
  return v;
}

std::string String(const Json::Value& value, const std::string& field)
{
  if (!value.isString())
  {
    Fail(field, "must be a string");
  }
  return value.asString();
}

void CheckKeys(
  const Json::Value& object, const std::string& field, const std::set<std::string>& allowed)
{
  for (const std::string& key : object.getMemberNames())
  {
    if (!allowed.count(key))
    {
      Fail(Join(field, key), "is not a field of this format (misspelt?)");
    }
  }
}

const Json::Value& Required(const Json::Value& object, const std::string& field, const char* key)
{
  if (!object.isMember(key))
  {
    Fail(Join(field, key), "is missing");
  }
  return object[key];
}

int ParseBlendMode(const Json::Value& value, const std::string& field)
{
  const int mode = vtkMedVisPresetLibrary::BlendModeFromString(String(value, field).c_str());
  if (mode < 0)
  {
    Fail(field,
      "must be one of composite, mip, minip, average, additive (is \"" + value.asString() + "\")");
  }
  return mode;
}

// Reads the below/above-window overrides object.
void ParseOverride(const Json::Value& value, const std::string& field, bool& hasColor,
  double color[3], bool& hasOpacity, double& opacity)
{
  if (!value.isObject())
  {
    Fail(field, "must be an object with \"color\" and/or \"opacity\"");
  }
  CheckKeys(value, field, { "color", "opacity" });
  if (value.empty())
  {
    Fail(field, "must hold \"color\" and/or \"opacity\"");
  }
  if (value.isMember("color"))
  {
    const Json::Value& c = value["color"];
    const std::string f = Join(field, "color");
    if (!c.isArray() || c.size() != 3)
    {
      Fail(f, "must be [r, g, b]");
    }
    for (Json::ArrayIndex k = 0; k < 3; ++k)
    {
      color[k] = UnitNumber(c[k], Index(f, k));
    }
    hasColor = true;
  }
  if (value.isMember("opacity"))
  {
    opacity = UnitNumber(value["opacity"], Join(field, "opacity"));
    hasOpacity = true;
  }
}

// Reads a list of control points [t, v1, ..., vn] with t strictly increasing and v in [0, 1].
template <size_t N>
std::vector<std::array<double, N>> ParsePoints(const Json::Value& value, const std::string& field)
{
  if (!value.isArray() || value.empty())
  {
    Fail(field, "must be a non-empty array of points");
  }
  std::vector<std::array<double, N>> points;
  for (Json::ArrayIndex i = 0; i < value.size(); ++i)
  {
    const Json::Value& p = value[i];
    const std::string f = Index(field, i);
    if (!p.isArray() || p.size() != N)
    {
      Fail(f, N == 2 ? "must be [t, opacity]" : "must be [t, r, g, b]");
    }
    std::array<double, N> point;
    point[0] = Number(p[0], Index(f, 0));
    for (Json::ArrayIndex k = 1; k < N; ++k)
    {
      point[k] = UnitNumber(p[k], Index(f, k));
    }
    if (!points.empty() && !(point[0] > points.back()[0]))
    {
      std::ostringstream msg;
      msg << "t must increase from point to point (" << point[0] << " after " << points.back()[0]
          << ")";
      Fail(Index(f, 0), msg.str());
    }
    points.push_back(point);
  }
  return points;
}

Preset ParsePreset(const Json::Value& value, const std::string& field, bool topLevel)
{
  if (!value.isObject())
  {
    Fail(field.empty() ? "(top level)" : field, "must be an object");
  }
  std::set<std::string> keys = { "name", "description", "modality", "window", "blendMode",
    "defaultFor", "interpolation", "colorSpace", "scalarOpacityUnitDistance", "color", "opacity",
    "belowWindow", "aboveWindow", "comment" };
  if (topLevel)
  {
    keys.insert("formatVersion");
  }
  CheckKeys(value, field, keys);
  Preset p;
  p.Name = String(Required(value, field, "name"), Join(field, "name"));
  if (p.Name.empty() || p.Name.size() > 64 ||
    std::any_of(p.Name.begin(), p.Name.end(), [](unsigned char c) { return !std::isprint(c); }))
  {
    Fail(Join(field, "name"), "must be 1 to 64 printable characters");
  }
  p.Description = String(Required(value, field, "description"), Join(field, "description"));
  const std::string modality =
    Lower(String(Required(value, field, "modality"), Join(field, "modality")));
  if (modality == "ct" || modality == "mr")
  {
    p.Modality = modality == "ct" ? "CT" : "MR";
  }
  else if (modality == "any")
  {
    p.Modality = "any";
  }
  else
  {
    Fail(Join(field, "modality"), "must be \"CT\", \"MR\" or \"any\"");
  }

  const Json::Value& window = Required(value, field, "window");
  const std::string wf = Join(field, "window");
  if (!window.isObject())
  {
    Fail(wf, "must be an object {\"width\": W, \"level\": L}");
  }
  CheckKeys(window, wf, { "width", "level" });
  p.Width = Number(Required(window, wf, "width"), Join(wf, "width"));
  p.Level = Number(Required(window, wf, "level"), Join(wf, "level"));
  if (!(p.Width > 0.0))
  {
    Fail(Join(wf, "width"), "must be positive");
  }

  p.BlendMode = ParseBlendMode(Required(value, field, "blendMode"), Join(field, "blendMode"));
  if (value.isMember("defaultFor"))
  {
    const Json::Value& d = value["defaultFor"];
    const std::string df = Join(field, "defaultFor");
    if (!d.isArray())
    {
      Fail(df, "must be an array of blend mode names");
    }
    for (Json::ArrayIndex i = 0; i < d.size(); ++i)
    {
      p.DefaultFor.push_back(ParseBlendMode(d[i], Index(df, i)));
    }
  }
  if (value.isMember("interpolation"))
  {
    const std::string f = Join(field, "interpolation");
    const std::string v = Lower(String(value["interpolation"], f));
    if (v == "linear")
    {
      p.Interpolation = VTK_LINEAR_INTERPOLATION;
    }
    else if (v == "nearest")
    {
      p.Interpolation = VTK_NEAREST_INTERPOLATION;
    }
    else
    {
      Fail(f, "must be \"linear\" or \"nearest\"");
    }
  }
  if (value.isMember("colorSpace"))
  {
    const std::string f = Join(field, "colorSpace");
    const std::string v = Lower(String(value["colorSpace"], f));
    if (v == "rgb")
    {
      p.ColorSpace = VTK_CTF_RGB;
    }
    else if (v == "hsv")
    {
      p.ColorSpace = VTK_CTF_HSV;
    }
    else if (v == "lab")
    {
      p.ColorSpace = VTK_CTF_LAB;
    }
    else
    {
      Fail(f, "must be \"rgb\", \"hsv\" or \"lab\"");
    }
  }
  const std::string uf = Join(field, "scalarOpacityUnitDistance");
  p.UnitDistance = Number(Required(value, field, "scalarOpacityUnitDistance"), uf);
  if (!(p.UnitDistance > 0.0))
  {
    Fail(uf, "must be positive (world units, mm)");
  }
  p.Color = ParsePoints<4>(Required(value, field, "color"), Join(field, "color"));
  p.Opacity = ParsePoints<2>(Required(value, field, "opacity"), Join(field, "opacity"));
  if (value.isMember("belowWindow"))
  {
    ParseOverride(value["belowWindow"], Join(field, "belowWindow"), p.HasBelowColor, p.BelowColor,
      p.HasBelowOpacity, p.BelowOpacity);
  }
  if (value.isMember("aboveWindow"))
  {
    ParseOverride(value["aboveWindow"], Join(field, "aboveWindow"), p.HasAboveColor, p.AboveColor,
      p.HasAboveOpacity, p.AboveOpacity);
  }
  if (value.isMember("comment"))
  {
    String(value["comment"], Join(field, "comment"));
  }
  return p;
}

// Where this shared library lives (empty when unknown), to find the installed presets beside it.
std::string LibraryDirectory()
{
#ifdef MEDVIS_HAVE_DLADDR
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&LibraryDirectory), &info) && info.dli_fname)
  {
    const std::string path = vtksys::SystemTools::CollapseFullPath(info.dli_fname);
    return vtksys::SystemTools::GetFilenamePath(path);
  }
#endif
  return std::string();
}

bool IsDirectory(const std::string& path)
{
  return !path.empty() && vtksys::SystemTools::FileIsDirectory(path);
}
}

//------------------------------------------------------------------------------
class vtkMedVisPresetLibrary::vtkInternals
{
public:
  std::vector<Preset> Presets;
  std::string BuiltInDirectory;

  const Preset* Find(const char* name) const
  {
    if (!name)
    {
      return nullptr;
    }
    const std::string key = Lower(name);
    for (const Preset& p : this->Presets)
    {
      if (Lower(p.Name) == key)
      {
        return &p;
      }
    }
    return nullptr;
  }

  const Preset* At(int i) const
  {
    return i >= 0 && i < static_cast<int>(this->Presets.size()) ? &this->Presets[i] : nullptr;
  }

  void Add(const Preset& preset)
  {
    const std::string key = Lower(preset.Name);
    for (Preset& p : this->Presets)
    {
      if (Lower(p.Name) == key)
      {
        p = preset;
        return;
      }
    }
    this->Presets.push_back(preset);
  }
};

vtkStandardNewMacro(vtkMedVisPresetLibrary);

//------------------------------------------------------------------------------
vtkMedVisPresetLibrary::vtkMedVisPresetLibrary()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkMedVisPresetLibrary::~vtkMedVisPresetLibrary() = default;

//------------------------------------------------------------------------------
int vtkMedVisPresetLibrary::BlendModeFromString(const char* name)
{
  if (!name)
  {
    return -1;
  }
  const std::string n = Lower(name);
  if (n == "composite")
    return vtkVolumeMapper::COMPOSITE_BLEND;
  if (n == "mip")
    return vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
  if (n == "minip")
    return vtkVolumeMapper::MINIMUM_INTENSITY_BLEND;
  if (n == "average")
    return vtkVolumeMapper::AVERAGE_INTENSITY_BLEND;
  if (n == "additive")
    return vtkVolumeMapper::ADDITIVE_BLEND;
  return -1;
}

//------------------------------------------------------------------------------
const char* vtkMedVisPresetLibrary::BlendModeToString(int blendMode)
{
  switch (blendMode)
  {
    case vtkVolumeMapper::COMPOSITE_BLEND:
      return "composite";
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      return "mip";
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      return "minip";
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      return "average";
    case vtkVolumeMapper::ADDITIVE_BLEND:
      return "additive";
    default:
      return nullptr;
  }
}

//------------------------------------------------------------------------------
bool vtkMedVisPresetLibrary::LoadFile(const char* path)
{
  if (!path || !*path)
  {
    vtkErrorMacro("LoadFile: no file name given");
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in || vtksys::SystemTools::FileIsDirectory(path))
  {
    vtkErrorMacro(<< path << ": cannot open the preset file");
    return false;
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size < 0 || size > MaximumFileSize)
  {
    vtkErrorMacro(<< path << ": not a preset file (larger than " << (MaximumFileSize >> 20)
                  << " MiB)");
    return false;
  }
  std::string text(static_cast<size_t>(size), '\0');
  in.read(&text[0], size);
  if (!in)
  {
    vtkErrorMacro(<< path << ": read error");
    return false;
  }

  Json::CharReaderBuilder builder;
  // Strict JSON: no comments, no trailing garbage, duplicate keys rejected (a typo'd second
  // "opacity" would otherwise silently win).
  Json::CharReaderBuilder::strictMode(&builder.settings_);
  std::unique_ptr<Json::CharReader> reader(builder.newCharReader());
  Json::Value root;
  std::string errors;
  if (!reader->parse(text.data(), text.data() + text.size(), &root, &errors))
  {
    while (!errors.empty() && (errors.back() == '\n' || errors.back() == ' '))
    {
      errors.pop_back();
    }
    vtkErrorMacro(<< path << ": malformed JSON: " << errors);
    return false;
  }

  std::vector<Preset> presets;
  try
  {
    if (!root.isObject())
    {
      Fail("(top level)", "must be an object");
    }
    const Json::Value& version = Required(root, "", "formatVersion");
    if (!version.isInt() || version.asInt() != 1)
    {
      Fail("formatVersion", "must be 1 (the only version this library reads)");
    }
    if (root.isMember("presets"))
    {
      CheckKeys(root, "", { "formatVersion", "presets", "comment" });
      const Json::Value& list = root["presets"];
      if (!list.isArray() || list.empty())
      {
        Fail("presets", "must be a non-empty array of presets");
      }
      for (Json::ArrayIndex i = 0; i < list.size(); ++i)
      {
        presets.push_back(ParsePreset(list[i], Index("presets", i), false));
      }
    }
    else
    {
      presets.push_back(ParsePreset(root, "", true));
    }
    std::set<std::string> names;
    for (size_t i = 0; i < presets.size(); ++i)
    {
      if (!names.insert(Lower(presets[i].Name)).second)
      {
        Fail(Index("presets", static_cast<Json::ArrayIndex>(i)) + ".name",
          "\"" + presets[i].Name + "\" appears twice in this file");
      }
    }
  }
  catch (const ParseError& e)
  {
    vtkErrorMacro(<< path << ": field " << e.Field << ": " << e.Message
                  << "; no preset of this file was loaded");
    return false;
  }
  for (Preset& p : presets)
  {
    p.FileName = path;
    this->Internals->Add(p);
  }
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
bool vtkMedVisPresetLibrary::LoadDirectory(const char* dir)
{
  if (!dir || !*dir || !vtksys::SystemTools::FileIsDirectory(dir))
  {
    vtkErrorMacro(<< (dir ? dir : "(null)") << ": not a folder of presets");
    return false;
  }
  vtksys::Directory listing;
  if (!listing.Load(dir))
  {
    vtkErrorMacro(<< dir << ": cannot list the folder");
    return false;
  }
  std::vector<std::string> files;
  for (unsigned long i = 0; i < listing.GetNumberOfFiles(); ++i)
  {
    const std::string name = listing.GetFile(i);
    const std::string path = std::string(dir) + "/" + name;
    if (name.size() > 5 && Lower(name.substr(name.size() - 5)) == ".json" && name[0] != '.' &&
      !vtksys::SystemTools::FileIsDirectory(path))
    {
      files.push_back(path);
    }
  }
  if (files.empty())
  {
    vtkErrorMacro(<< dir << ": holds no .json preset file");
    return false;
  }
  std::sort(files.begin(), files.end());
  bool ok = true;
  for (const std::string& file : files)
  {
    ok = this->LoadFile(file.c_str()) && ok;
  }
  return ok;
}

//------------------------------------------------------------------------------
const char* vtkMedVisPresetLibrary::GetBuiltInPresetDirectory()
{
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("MEDVIS_PRESET_DIR"))
  {
    if (*env)
    {
      candidates.emplace_back(env);
    }
  }
  const std::string libDir = LibraryDirectory();
  if (!libDir.empty())
  {
    candidates.push_back(
      vtksys::SystemTools::CollapseFullPath(MEDVIS_PRESET_RELATIVE_INSTALL_DIR, libDir));
  }
  candidates.emplace_back(MEDVIS_PRESET_SOURCE_DIR);
  candidates.emplace_back(MEDVIS_PRESET_INSTALL_DIR);
  for (const std::string& c : candidates)
  {
    if (IsDirectory(c))
    {
      this->Internals->BuiltInDirectory = c;
      return this->Internals->BuiltInDirectory.c_str();
    }
  }
  return nullptr;
}

//------------------------------------------------------------------------------
bool vtkMedVisPresetLibrary::LoadBuiltInPresets()
{
  const char* dir = this->GetBuiltInPresetDirectory();
  if (!dir)
  {
    vtkErrorMacro("no preset folder found: set MEDVIS_PRESET_DIR, or install MedVis (presets in "
      << MEDVIS_PRESET_INSTALL_DIR << ")");
    return false;
  }
  return this->LoadDirectory(dir);
}

//------------------------------------------------------------------------------
void vtkMedVisPresetLibrary::RemoveAllPresets()
{
  this->Internals->Presets.clear();
  this->Modified();
}

//------------------------------------------------------------------------------
int vtkMedVisPresetLibrary::GetNumberOfPresets()
{
  return static_cast<int>(this->Internals->Presets.size());
}

//------------------------------------------------------------------------------
const char* vtkMedVisPresetLibrary::GetPresetName(int i)
{
  const Preset* p = this->Internals->At(i);
  return p ? p->Name.c_str() : nullptr;
}

//------------------------------------------------------------------------------
const char* vtkMedVisPresetLibrary::GetPresetDescription(int i)
{
  const Preset* p = this->Internals->At(i);
  return p ? p->Description.c_str() : nullptr;
}

//------------------------------------------------------------------------------
const char* vtkMedVisPresetLibrary::GetPresetModality(int i)
{
  const Preset* p = this->Internals->At(i);
  return p ? p->Modality.c_str() : nullptr;
}

//------------------------------------------------------------------------------
const char* vtkMedVisPresetLibrary::GetPresetFileName(int i)
{
  const Preset* p = this->Internals->At(i);
  return p ? p->FileName.c_str() : nullptr;
}

//------------------------------------------------------------------------------
int vtkMedVisPresetLibrary::FindPreset(const char* name)
{
  const Preset* p = this->Internals->Find(name);
  return p ? static_cast<int>(p - this->Internals->Presets.data()) : -1;
}

//------------------------------------------------------------------------------
bool vtkMedVisPresetLibrary::GetPresetWindowLevel(const char* name, double& window, double& level)
{
  const Preset* p = this->Internals->Find(name);
  if (!p)
  {
    return false;
  }
  window = p->Width;
  level = p->Level;
  return true;
}

//------------------------------------------------------------------------------
int vtkMedVisPresetLibrary::GetPresetBlendMode(const char* name)
{
  const Preset* p = this->Internals->Find(name);
  return p ? p->BlendMode : -1;
}

//------------------------------------------------------------------------------
const char* vtkMedVisPresetLibrary::GetDefaultPresetName(const char* modality, int blendMode)
{
  const std::string m = Lower(modality ? modality : "");
  const auto& presets = this->Internals->Presets;
  auto ofModality = [&](const Preset& p) { return Lower(p.Modality) == m; };
  for (const Preset& p : presets)
  {
    if (ofModality(p) &&
      std::find(p.DefaultFor.begin(), p.DefaultFor.end(), blendMode) != p.DefaultFor.end())
    {
      return p.Name.c_str();
    }
  }
  for (const Preset& p : presets)
  {
    if (ofModality(p) && p.BlendMode == blendMode)
    {
      return p.Name.c_str();
    }
  }
  for (const Preset& p : presets)
  {
    if (ofModality(p))
    {
      return p.Name.c_str();
    }
  }
  for (const Preset& p : presets)
  {
    if (p.Modality == "any")
    {
      return p.Name.c_str();
    }
  }
  return nullptr;
}

//------------------------------------------------------------------------------
bool vtkMedVisPresetLibrary::ApplyToProperty(const char* name, vtkVolumeProperty* property)
{
  const Preset* p = this->Internals->Find(name);
  if (!p)
  {
    vtkErrorMacro(<< "unknown preset \"" << (name ? name : "(null)") << "\" ("
                  << this->Internals->Presets.size() << " presets loaded)");
    return false;
  }
  if (!property)
  {
    vtkErrorMacro("ApplyToProperty: no volume property given");
    return false;
  }
  const double lo = p->Level - 0.5 * p->Width;

  // The preset's curves in window units, evaluated by VTK's own functions so that the values at
  // the window edges follow the preset's colour space exactly; then cut to t in [0, 1] and mapped
  // to data values over the default window. The cut keeps the functions' range equal to the
  // window, which is what lets the mapper's SetWindow stretch the preset without a rebuild.
  vtkNew<vtkColorTransferFunction> colorT;
  colorT->SetColorSpace(p->ColorSpace);
  for (const auto& c : p->Color)
  {
    colorT->AddRGBPoint(c[0], c[1], c[2], c[3]);
  }
  vtkNew<vtkPiecewiseFunction> opacityT;
  for (const auto& o : p->Opacity)
  {
    opacityT->AddPoint(o[0], o[1]);
  }

  // Points closer than this (in window units) to an edge are represented by the edge point.
  const double eps = 1e-9;
  auto dataValue = [&](double t)
  { return t >= 1.0 ? p->Level + 0.5 * p->Width : lo + t * p->Width; };

  vtkNew<vtkColorTransferFunction> color;
  color->SetColorSpace(p->ColorSpace);
  color->ClampingOn();
  double rgb[3];
  colorT->GetColor(0.0, rgb);
  color->AddRGBPoint(dataValue(0.0), rgb[0], rgb[1], rgb[2]);
  for (const auto& c : p->Color)
  {
    if (c[0] > eps && c[0] < 1.0 - eps)
    {
      color->AddRGBPoint(dataValue(c[0]), c[1], c[2], c[3]);
    }
  }
  colorT->GetColor(1.0, rgb);
  color->AddRGBPoint(dataValue(1.0), rgb[0], rgb[1], rgb[2]);

  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->ClampingOn();
  opacity->AddPoint(dataValue(0.0), opacityT->GetValue(0.0));
  for (const auto& o : p->Opacity)
  {
    if (o[0] > eps && o[0] < 1.0 - eps)
    {
      opacity->AddPoint(dataValue(o[0]), o[1]);
    }
  }
  opacity->AddPoint(dataValue(1.0), opacityT->GetValue(1.0));

  property->SetColor(0, color);
  property->SetScalarOpacity(0, opacity);
  property->SetInterpolationType(p->Interpolation);
  property->SetScalarOpacityUnitDistance(0, p->UnitDistance);
  return true;
}

//------------------------------------------------------------------------------
bool vtkMedVisPresetLibrary::Apply(const char* name, vtkVolumeProperty* property,
  vtkMedVisRaycastMapper* mapper, double window, double level)
{
  const Preset* p = this->Internals->Find(name);
  if (!p)
  {
    vtkErrorMacro(<< "unknown preset \"" << (name ? name : "(null)") << "\" ("
                  << this->Internals->Presets.size() << " presets loaded)");
    return false;
  }
  if (!mapper || !property)
  {
    vtkErrorMacro("Apply: the volume property and the mapper must both be given");
    return false;
  }
  if (!std::isfinite(window) || !std::isfinite(level) || window < 0.0)
  {
    vtkErrorMacro(<< "Apply: bad window " << window << " / level " << level
                  << " (width > 0 to set it, 0 for the preset's default)");
    return false;
  }
  if (!this->ApplyToProperty(name, property))
  {
    return false;
  }
  if (window > 0.0)
  {
    mapper->SetWindowLevel(window, level);
  }
  else
  {
    mapper->SetWindowLevel(p->Width, p->Level);
  }
  mapper->SetBlendMode(p->BlendMode);
  if (p->HasBelowColor)
    mapper->SetBelowWindowColor(p->BelowColor[0], p->BelowColor[1], p->BelowColor[2]);
  else
    mapper->ClearBelowWindowColor();
  if (p->HasAboveColor)
    mapper->SetAboveWindowColor(p->AboveColor[0], p->AboveColor[1], p->AboveColor[2]);
  else
    mapper->ClearAboveWindowColor();
  if (p->HasBelowOpacity)
    mapper->SetBelowWindowOpacity(p->BelowOpacity);
  else
    mapper->ClearBelowWindowOpacity();
  if (p->HasAboveOpacity)
    mapper->SetAboveWindowOpacity(p->AboveOpacity);
  else
    mapper->ClearAboveWindowOpacity();
  return true;
}

//------------------------------------------------------------------------------
void vtkMedVisPresetLibrary::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfPresets: " << this->Internals->Presets.size() << "\n";
  for (const Preset& p : this->Internals->Presets)
  {
    os << indent.GetNextIndent() << p.Name << " (" << p.Modality << ", W " << p.Width << " L "
       << p.Level << ", " << BlendModeToString(p.BlendMode) << ") from " << p.FileName << "\n";
  }
}
