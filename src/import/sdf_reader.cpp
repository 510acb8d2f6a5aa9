// SDFormat through libsdformat (docs/import.md): every pose
// and axis resolved by the library's own frame semantics into the model frame.
#include <sdf/sdf.hh>

#include <cctype>
#include <stdexcept>

#include "import/model_graph.hpp"
#include "import/sdf_reader.hpp"

namespace ocmb::import {

namespace {

Vector3d ToEigen(const ignition::math::Vector3d& v) { return {v.X(), v.Y(), v.Z()}; }

int LineOf(const sdf::ElementPtr& e) {
  if (!e) return 0;
  const std::optional<int> line = e->LineNumber();
  return line ? *line : 0;
}

// The library's first error, located when it gives a line.
[[noreturn]] void LibraryError(const sdf::Errors& errors, const std::string& file) {
  const sdf::Error& e = errors.front();
  std::string message = "SDFormat: " + e.Message();
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  if (errors.size() > 1) message += " (and " + std::to_string(errors.size() - 1) + " more error(s))";
  Fail(file, e.LineNumber() ? *e.LineNumber() : 0, message);
}

// The 1-based line of the first <sdf element, or 0.
int LineOfSdfElement(const std::string& text) {
  for (size_t at = text.find("<sdf"); at != std::string::npos; at = text.find("<sdf", at + 1)) {
    const char next = at + 4 < text.size() ? text[at + 4] : ' ';
    if (std::isspace(static_cast<unsigned char>(next)) || next == '>')
      return LineAt(text, at);
  }
  return 0;
}

// libsdformat reports a bad file as sdf::Errors, except that its version
// converter throws std::invalid_argument (from std::stoi) when <sdf version>
// is not numbers ("x.8", "1.x", ".8"). Any exception becomes an InputError.
sdf::Errors LoadRoot(sdf::Root& root, const std::string& text, const sdf::ParserConfig& config, const std::string& file) {
  try {
    return root.LoadSdfString(text, config);
  } catch (const std::invalid_argument& e) {
    Fail(file, LineOfSdfElement(text),
         std::string("<sdf> version: libsdformat threw std::invalid_argument (") + e.what() +
             ") reading the file; it does so when the version attribute is not MAJOR.MINOR: write the SDFormat version "
             "the file follows, such as version=\"1.9\"");
  } catch (const std::exception& e) {
    Fail(file, 0, std::string("SDFormat: libsdformat threw an exception (") + e.what() +
                      ") reading the file instead of reporting an error; check the file against the SDFormat specification");
  }
}

const sdf::Model* ChooseModel(const sdf::Root& root, const std::string& file, const std::string& wanted) {
  std::vector<const sdf::Model*> models;
  if (root.Model()) models.push_back(root.Model());
  for (uint64_t w = 0; w < root.WorldCount(); ++w)
    for (uint64_t m = 0; m < root.WorldByIndex(w)->ModelCount(); ++m) models.push_back(root.WorldByIndex(w)->ModelByIndex(m));
  std::string names;
  for (const sdf::Model* m : models) names += (names.empty() ? "" : ", ") + m->Name();
  if (!wanted.empty()) {
    for (const sdf::Model* m : models)
      if (m->Name() == wanted) return m;
    Fail(file, 0, "--model '" + wanted + "' names no model in the file; its models: " + (names.empty() ? "none" : names));
  }
  if (models.empty()) Fail(file, 0, "the file holds no <model>; ocmb imports a model's links and joints");
  if (models.size() > 1) Fail(file, 0, "the file holds " + std::to_string(models.size()) + " models (" + names + "); choose one with --model NAME");
  return models[0];
}

}  // namespace

ModelGraph ReadSdf(const std::string& text, const std::string& file, const ImportOptions& options) {
  sdf::Console::Instance()->SetQuiet(true);
  sdf::ParserConfig config;
  // Nothing is fetched: a URI the file would resolve is refused (the text was checked for <include> too).
  config.SetFindCallback([](const std::string&) { return std::string(); });
  config.SetWarningsPolicy(sdf::EnforcementPolicy::LOG);
  config.SetDeprecatedElementsPolicy(sdf::EnforcementPolicy::LOG);
  sdf::Root root;
  const sdf::Errors errors = LoadRoot(root, text, config, file);
  if (!errors.empty()) LibraryError(errors, file);
  const sdf::Model* model = ChooseModel(root, file, options.model);
  if (model->ModelCount() > 0)
    Fail(file, LineOf(model->ModelByIndex(0)->Element()),
         "model '" + model->Name() + "' nests model '" + model->ModelByIndex(0)->Name() + "'; ocmb imports one flat model (merge the nested one)");

  ModelGraph g;
  g.format = "SDFormat, read as version " + root.Version();
  g.model = model->Name();
  g.bodies.push_back("world");
  g.origin["world"] = Vector3d::Zero();
  for (uint64_t i = 0; i < model->LinkCount(); ++i) {
    const sdf::Link* link = model->LinkByIndex(i);
    ignition::math::Pose3d pose;
    if (const sdf::Errors e = link->SemanticPose().Resolve(pose, "__model__"); !e.empty()) LibraryError(e, file);
    g.bodies.push_back(link->Name());
    g.origin[link->Name()] = ToEigen(pose.Pos());
    g.line[link->Name()] = LineOf(link->Element());
  }
  for (uint64_t i = 0; i < model->JointCount(); ++i) {
    const sdf::Joint* j = model->JointByIndex(i);
    Edge e;
    e.element = "joint '" + j->Name() + "'";
    e.line = LineOf(j->Element());
    const auto body = [&](bool parent) {
      const std::string& named = parent ? j->ParentLinkName() : j->ChildLinkName();
      if (named == "world") return named;
      std::string link;
      const sdf::Errors err = parent ? j->ResolveParentLink(link) : j->ResolveChildLink(link);
      if (!err.empty()) LibraryError(err, file);
      return link;
    };
    e.parent = body(true);
    e.child = body(false);
    ignition::math::Pose3d pose;
    if (const sdf::Errors err = j->SemanticPose().Resolve(pose, "__model__"); !err.empty()) LibraryError(err, file);
    const Vector3d point = ToEigen(pose.Pos());
    const auto axis = [&](unsigned k) {
      const sdf::JointAxis* a = j->Axis(k);
      if (!a) Fail(file, e.line, e.element + " has no <axis" + (k ? "2" : "") + ">; give its direction with <xyz>");
      ignition::math::Vector3d xyz;
      if (const sdf::Errors err = a->ResolveXyz(xyz, "__model__"); !err.empty()) LibraryError(err, file);
      if (xyz.Length() < 1e-12) Fail(file, e.line, e.element + ": its axis is the zero vector");
      return ToEigen(xyz.Normalized());
    };
    switch (j->Type()) {
      case sdf::JointType::REVOLUTE:
      case sdf::JointType::CONTINUOUS:
        e.joints.push_back(MakeRevolute(j->Name(), axis(0), point));
        break;
      case sdf::JointType::PRISMATIC:
        e.joints.push_back(MakePrismatic(j->Name(), axis(0)));
        break;
      case sdf::JointType::BALL:
        e.joints.push_back(MakeSpherical(j->Name(), point));
        break;
      case sdf::JointType::UNIVERSAL: {
        const Vector3d u1 = axis(0), u2 = axis(1);
        if (u1.cross(u2).norm() < 1e-6) Fail(file, e.line, e.element + ": the two axes of a universal joint are parallel");
        e.joints.push_back(MakeUniversal(j->Name(), point, u1, u2));
        break;
      }
      case sdf::JointType::FIXED:
        e.kind = EdgeKind::kFixed;
        break;
      case sdf::JointType::SCREW:
      case sdf::JointType::GEARBOX:
      case sdf::JointType::REVOLUTE2:
      case sdf::JointType::INVALID: {
        const std::string type = j->Element() && j->Element()->HasAttribute("type") ? j->Element()->Get<std::string>("type") : "invalid";
        Fail(file, e.line, e.element + " is a " + type + " joint; ocmb imports revolute, continuous, prismatic, ball, "
                               "universal and fixed joints (a " + type + " couples or adds motions it cannot model)");
      }
    }
    g.edges.push_back(std::move(e));
  }
  return g;
}

}  // namespace ocmb::import
