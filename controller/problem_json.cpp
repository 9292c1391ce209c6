#include "problem_json.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include <fmt/format.h>

#include "input_error.h"

namespace clearance {
namespace {

using nlohmann::json;

constexpr const char* kNonFiniteTokens[] = {"NaN", "-NaN", "Infinity", "-Infinity"};

bool IsNonFiniteToken(const std::string& text) {
  for (const char* t : kNonFiniteTokens) {
    if (text == t) return true;
  }
  return false;
}

// Writers such as Python's json module emit the non-standard literals NaN and Infinity. Quote
// them (outside strings) so the file parses and the field check can name the offending field.
std::string QuoteNonFiniteLiterals(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < text.size()) {
        out += text[++i];
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') in_string = true;
    bool replaced = false;
    for (const char* t : kNonFiniteTokens) {
      const size_t len = std::char_traits<char>::length(t);
      if (text.compare(i, len, t) == 0) {
        out += '"';
        out += t;
        out += '"';
        i += len - 1;
        replaced = true;
        break;
      }
    }
    if (!replaced) out += c;
  }
  return out;
}

class Reader {
 public:
  Reader(std::string source, std::vector<std::string>* warnings)
      : source_(std::move(source)), warnings_(warnings) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    throw InputError(fmt::format("{}: {}: {}", source_, field, what));
  }

  const json& Object(const json& j, const std::string& field) const {
    if (!j.is_object()) Fail(field, fmt::format("must be an object, got {}", j.type_name()));
    return j;
  }

  const json& Member(const json& j, const char* key, const std::string& path) const {
    const auto it = j.find(key);
    if (it == j.end()) Fail(Join(path, key), "missing");
    return *it;
  }

  double Number(const json& j, const std::string& field) const {
    if (j.is_string() && IsNonFiniteToken(j.get<std::string>())) {
      Fail(field, fmt::format("must be finite, got {}", j.get<std::string>()));
    }
    if (!j.is_number()) Fail(field, fmt::format("must be a number, got {}", Describe(j)));
    const double v = j.get<double>();
    if (!std::isfinite(v)) Fail(field, "must be finite");
    return v;
  }

  double Number(const json& parent, const char* key, const std::string& path) const {
    return Number(Member(parent, key, path), Join(path, key));
  }

  void OptionalNumber(const json& parent, const char* key, const std::string& path, double* out) const {
    if (parent.contains(key)) *out = Number(parent, key, path);
  }

  int Integer(const json& parent, const char* key, const std::string& path) const {
    const json& j = Member(parent, key, path);
    if (!j.is_number_integer()) Fail(Join(path, key), fmt::format("must be an integer, got {}", Describe(j)));
    return j.get<int>();
  }

  bool Boolean(const json& parent, const char* key, const std::string& path) const {
    const json& j = Member(parent, key, path);
    if (!j.is_boolean()) Fail(Join(path, key), fmt::format("must be true or false, got {}", Describe(j)));
    return j.get<bool>();
  }

  std::vector<double> Array(const json& j, const std::string& field, size_t size) const {
    if (!j.is_array()) Fail(field, fmt::format("must be an array of {} numbers, got {}", size, Describe(j)));
    if (j.size() != size) Fail(field, fmt::format("must have {} entries, got {}", size, j.size()));
    std::vector<double> out;
    for (size_t i = 0; i < j.size(); ++i) out.push_back(Number(j[i], fmt::format("{}[{}]", field, i)));
    return out;
  }

  void Known(const json& j, const std::string& path, std::initializer_list<const char*> keys) const {
    if (warnings_ == nullptr) return;
    const std::set<std::string> known(keys.begin(), keys.end());
    for (const auto& item : j.items()) {
      if (!known.count(item.key())) {
        warnings_->push_back(fmt::format("{}: {}: unknown key, ignored", source_, Join(path, item.key().c_str())));
      }
    }
  }

  static std::string Join(const std::string& path, const char* key) {
    return path.empty() ? std::string(key) : path + "." + key;
  }

 private:
  static std::string Describe(const json& j) {
    std::string text = j.dump();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return fmt::format("{} {}", j.type_name(), text);
  }

  std::string source_;
  std::vector<std::string>* warnings_;
};

SideObject ReadSideObject(const Reader& r, const json& j, const std::string& path) {
  r.Object(j, path);
  r.Known(j, path, {"d_ref", "s_lon", "a", "b"});
  SideObject o;
  o.d_ref = r.Number(j, "d_ref", path);
  o.s_lon = r.Number(j, "s_lon", path);
  o.safety.a = r.Number(j, "a", path);
  o.safety.b = r.Number(j, "b", path);
  return o;
}

std::optional<SideObject> ReadOptionalSide(const Reader& r, const json& stage, const char* key,
                                           const std::string& path) {
  const auto it = stage.find(key);
  if (it == stage.end() || it->is_null()) return std::nullopt;
  return ReadSideObject(r, *it, Reader::Join(path, key));
}

json SideToJson(const std::optional<SideObject>& o) {
  if (!o) return nullptr;
  return {{"d_ref", o->d_ref}, {"s_lon", o->s_lon}, {"a", o->safety.a}, {"b", o->safety.b}};
}

json VectorToJson(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

}  // namespace

MpcProblem ProblemFromJson(const json& j, const std::string& source, std::vector<std::string>* warnings) {
  const Reader r(source, warnings);
  r.Object(j, "(top level)");
  r.Known(j, "", {"version", "horizon", "vehicle", "weights", "biasing", "x0", "stages"});
  const int version = r.Integer(j, "version", "");
  if (version != 1) r.Fail("version", fmt::format("unsupported version {} (this program reads 1)", version));

  MpcProblem p;
  const json& h = r.Object(r.Member(j, "horizon", ""), "horizon");
  r.Known(h, "horizon", {"N", "Ts"});
  p.horizon.N = r.Integer(h, "N", "horizon");
  p.horizon.Ts = r.Number(h, "Ts", "horizon");

  const json& v = r.Object(r.Member(j, "vehicle", ""), "vehicle");
  r.Known(v, "vehicle", {"tau", "kappa_min", "kappa_max", "u_min", "u_max"});
  p.vehicle.tau = r.Number(v, "tau", "vehicle");
  p.vehicle.kappa_min = r.Number(v, "kappa_min", "vehicle");
  p.vehicle.kappa_max = r.Number(v, "kappa_max", "vehicle");
  p.vehicle.u_min = r.Number(v, "u_min", "vehicle");
  p.vehicle.u_max = r.Number(v, "u_max", "vehicle");

  const json& w = r.Object(r.Member(j, "weights", ""), "weights");
  r.Known(w, "weights", {"q_lat", "q_heading", "q_curvature", "r_input", "p_lat", "p_heading",
                         "p_curvature", "slack_linear", "slack_quadratic"});
  p.weights.q_lat = r.Number(w, "q_lat", "weights");
  p.weights.q_heading = r.Number(w, "q_heading", "weights");
  p.weights.q_curvature = r.Number(w, "q_curvature", "weights");
  p.weights.r_input = r.Number(w, "r_input", "weights");
  p.weights.p_lat = r.Number(w, "p_lat", "weights");
  p.weights.p_heading = r.Number(w, "p_heading", "weights");
  p.weights.p_curvature = r.Number(w, "p_curvature", "weights");
  p.weights.slack_linear = r.Number(w, "slack_linear", "weights");
  p.weights.slack_quadratic = r.Number(w, "slack_quadratic", "weights");

  if (j.contains("biasing")) {
    const json& b = r.Object(j["biasing"], "biasing");
    r.Known(b, "biasing", {"enabled", "alpha", "s_target"});
    p.biasing.enabled = r.Boolean(b, "enabled", "biasing");
    r.OptionalNumber(b, "alpha", "biasing", &p.biasing.alpha);
    r.OptionalNumber(b, "s_target", "biasing", &p.biasing.s_target);
  }

  const std::vector<double> x0 = r.Array(r.Member(j, "x0", ""), "x0", kStateSize);
  for (int i = 0; i < kStateSize; ++i) p.x0(i) = x0[i];

  const json& stages = r.Member(j, "stages", "");
  if (!stages.is_array()) r.Fail("stages", fmt::format("must be an array, got {}", stages.type_name()));
  for (size_t k = 0; k < stages.size(); ++k) {
    const std::string path = fmt::format("stages[{}]", k);
    const json& s = r.Object(stages[k], path);
    r.Known(s, path, {"v", "ref", "e_lat_min", "e_lat_max", "left", "right"});
    Stage st;
    st.v = r.Number(s, "v", path);
    const std::vector<double> ref = r.Array(r.Member(s, "ref", path), path + ".ref", 4);
    st.ref = {ref[0], ref[1], ref[2], ref[3]};
    st.e_lat_min = r.Number(s, "e_lat_min", path);
    st.e_lat_max = r.Number(s, "e_lat_max", path);
    st.left = ReadOptionalSide(r, s, "left", path);
    st.right = ReadOptionalSide(r, s, "right", path);
    p.stages.push_back(st);
  }

  try {
    p.Validate();
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", source, e.what()));
  }
  return p;
}

MpcProblem LoadProblemFile(const std::string& path, std::vector<std::string>* warnings) {
  if (std::filesystem::is_directory(path)) throw InputError(fmt::format("{}: is a directory, not a problem file", path));
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot open file", path));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  json j;
  try {
    j = json::parse(QuoteNonFiniteLiterals(text));
  } catch (const json::parse_error& e) {
    throw InputError(fmt::format("{}: not valid JSON: {}", path, e.what()));
  }
  return ProblemFromJson(j, path, warnings);
}

json ProblemToJson(const MpcProblem& p) {
  json stages = json::array();
  for (const Stage& st : p.stages) {
    stages.push_back({{"v", st.v},
                      {"ref", {st.ref.x, st.ref.y, st.ref.theta, st.ref.kappa}},
                      {"e_lat_min", st.e_lat_min},
                      {"e_lat_max", st.e_lat_max},
                      {"left", SideToJson(st.left)},
                      {"right", SideToJson(st.right)}});
  }
  const Weights& w = p.weights;
  return {{"version", 1},
          {"horizon", {{"N", p.horizon.N}, {"Ts", p.horizon.Ts}}},
          {"vehicle",
           {{"tau", p.vehicle.tau},
            {"kappa_min", p.vehicle.kappa_min},
            {"kappa_max", p.vehicle.kappa_max},
            {"u_min", p.vehicle.u_min},
            {"u_max", p.vehicle.u_max}}},
          {"weights",
           {{"q_lat", w.q_lat},
            {"q_heading", w.q_heading},
            {"q_curvature", w.q_curvature},
            {"r_input", w.r_input},
            {"p_lat", w.p_lat},
            {"p_heading", w.p_heading},
            {"p_curvature", w.p_curvature},
            {"slack_linear", w.slack_linear},
            {"slack_quadratic", w.slack_quadratic}}},
          {"biasing",
           {{"enabled", p.biasing.enabled}, {"alpha", p.biasing.alpha}, {"s_target", p.biasing.s_target}}},
          {"x0", VectorToJson(p.x0)},
          {"stages", stages}};
}

void WriteJsonFile(const std::string& path, const json& j) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw InputError(fmt::format("{}: cannot write file", path));
    out << j.dump(1) << '\n';
    if (!out) throw InputError(fmt::format("{}: write failed", path));
  }
  std::filesystem::rename(tmp, path);
}

json SolutionToJson(const SolverResult& r) {
  json x = json::array();
  for (const State& s : r.x) x.push_back(VectorToJson(s));
  return {{"status", ToString(r.status)},
          {"solver", r.solver},
          {"cost", r.cost},
          {"constraint_violation", r.constraint_violation},
          {"u", VectorToJson(r.z.u)},
          {"s", VectorToJson(r.z.s)},
          {"slack", VectorToJson(r.z.slack)},
          {"x", x},
          {"e_lat", VectorToJson(r.e_lat)},
          {"iterations", r.iterations},
          {"solve_time_ms", r.solve_time * 1e3},
          {"message", r.message}};
}

}  // namespace clearance
