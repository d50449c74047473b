#include "core/run/spec.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include <fmt/ranges.h>

#include "core/common/text_hash.hpp"
#include "core/io/option_emitter.hpp"
#include "core/io/option_reader.hpp"
#include "core/problems/registry.hpp"

namespace gaitopt {
namespace fs = std::filesystem;

void OutputOptions::visit(OptionVisitor& v) {
  v.option("dir", dir, "the report folder (gaitopt solve -o overrides it)",
           {.default_text = "reports/<spec name>"});
}

void SharedOptions::visit(OptionVisitor& v) {
  v.section("transcription", transcription, "the collocation scheme and the mesh", {.flow = true});
  v.option("derivatives", derivatives, "how derivatives are computed (the seed paper's comparison)",
           {}, derivative_method_unavailable);
  v.section("codegen", codegen, "compiling the generated derivative code");
  v.section("solver", solver, "IPOPT and its linear solver");
  // Finite differences give first derivatives only.
  v.check(!needs_second_derivatives(solver.hessian) || derivatives != DerivativeMethod::kFd,
          "solver.hessian", [&] {
            return fmt::format("'{}' needs second derivatives, which derivatives: fd does not "
                               "provide (finite differences give first derivatives only); use "
                               "hessian: limited-memory",
                               enum_name(solver.hessian));
          });
  v.check(!solver.finish.enabled() || derivatives != DerivativeMethod::kFd,
          "solver.finish.hessian", [] {
            return std::string("'exact' needs second derivatives, which derivatives: fd does not "
                               "provide (finite differences give first derivatives only); use "
                               "hessian: none");
          });
}

void SharedOptions::visit_output(OptionVisitor& v) {
  v.section("output", output, "where the report goes");
}

namespace {

void apply_override(YAML::Node& root, const std::string& assignment, SpecSource& source) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw Error(fmt::format("--set {}: expected key.path=value (e.g. --set solver.tol=1e-8)",
                            assignment));
  }
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("--set {}: the value is not valid YAML: {}", assignment, e.msg));
  }
  check_yaml_document(value, "--set " + assignment.substr(0, eq), kSpecLimits);
  std::vector<std::string> keys;
  std::stringstream ss(path);
  for (std::string k; std::getline(ss, k, '.');) {
    if (k.empty()) throw Error(fmt::format("--set {}: empty key in '{}'", assignment, path));
    keys.push_back(k);
  }
  YAML::Node cur = root;
  std::string walked;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    walked += (walked.empty() ? "" : ".") + keys[i];
    YAML::Node next = cur[keys[i]];
    if (!next || next.IsNull()) {
      cur[keys[i]] = YAML::Node(YAML::NodeType::Map);
      next = cur[keys[i]];
    } else if (!next.IsMap()) {
      throw Error(fmt::format("--set {}: '{}' is a single value in the spec, not a map of keys",
                              assignment, walked));
    }
    cur.reset(next);
  }
  cur[keys.back()] = value;
  source.overridden.insert(path);
}

const ProblemType& problem_type(const std::string& name) {
  for (const ProblemType& t : problem_types()) {
    if (t.name == name) return t;
  }
  throw InternalError("internal error: no problem registered as '" + name + "'");
}

}  // namespace

Spec load_spec(const std::string& file, const std::vector<std::string>& overrides) {
  auto source = std::make_shared<SpecSource>();
  source->file = file;
  source->base_dir = fs::path(file).parent_path().string();
  YAML::Node root = load_yaml_file(file, "spec file", kSpecLimits);
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  // A spec that is a single value or a list is refused before --set writes keys into it.
  MapReader(root, "", source);
  for (const auto& o : overrides) apply_override(root, o, *source);

  MapReader top(root, "", source);
  Spec spec;
  spec.file = file;
  spec.name = fs::path(file).stem().string();
  std::vector<std::string> names;
  for (const ProblemType& t : problem_types()) names.push_back(t.name);
  if (!top.has("problem")) {
    top.fail("problem", fmt::format("required key missing; valid choices: {}", fmt::join(names, ", ")));
  }
  spec.problem = top.choice("problem", "", names);
  std::shared_ptr<ProblemSection> section = problem_type(spec.problem).make_spec();
  section->read_problem(top);
  spec.problem_section = section;

  // The shared keys' defaults that the problem decides.
  spec.transcription.intervals = section->default_intervals();
  spec.transcription.min_intervals = section->min_intervals();
  spec.solver.max_iter = section->default_max_iter();
  spec.output.dir = (fs::path("reports") / spec.name).string();

  read_options(top, static_cast<SharedOptions&>(spec));
  section->read_guess(top, spec.transcription);
  OptionReader output(top);
  spec.visit_output(output);
  top.finish();
  for (const std::string& f : *source->files_read) {
    if (std::find(spec.input_files.begin(), spec.input_files.end(), f) == spec.input_files.end()) {
      spec.input_files.push_back(f);
    }
  }
  return spec;
}

std::string spec_hash(const Spec& spec) {
  std::string text = effective_spec_yaml(spec);
  for (const std::string& f : spec.input_files) {
    const std::string fingerprint = file_fingerprint(f);
    if (fingerprint.empty()) throw Error(fmt::format("{}: cannot read the file", f));
    text += fmt::format("\n# {}: {}", f, fingerprint);
  }
  return fnv1a_hex(text);
}

std::string effective_spec_yaml(const Spec& s) {
  YAML::Emitter e;
  e.SetDoublePrecision(10);
  e << YAML::BeginMap;
  e << YAML::Key << "problem" << YAML::Value << s.problem;
  s.problem_section->emit_problem(e);
  SharedOptions shared = s;  // visiting needs a mutable object; the copy is not changed
  OptionEmitter emitter(e);
  shared.visit(emitter);
  s.problem_section->emit_guess(e);
  shared.visit_output(emitter);
  e << YAML::EndMap;
  return e.c_str();
}

std::unique_ptr<ProblemSession> make_session(const Spec& spec) {
  return problem_type(spec.problem).make_session(*spec.problem_section, spec.transcription);
}

}  // namespace gaitopt
