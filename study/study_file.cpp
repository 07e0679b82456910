#include "study/study_file.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "sim/scene/scene_toml.hpp"

namespace study {
namespace {

namespace fs = std::filesystem;

struct Ctx {
  std::string file;
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const {
    throw StudyFileError(file, key, reason);
  }
};

void only_keys(const Ctx& c, const toml::table& t, const std::string& where,
               const std::set<std::string>& known) {
  for (const auto& [k, v] : t)
    if (!known.count(std::string(k.str()))) {
      std::string list;
      for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
      c.fail(where.empty() ? std::string(k.str()) : where + "." + std::string(k.str()),
             "unknown key (known: " + list + ")");
    }
}

std::optional<double> number_of(const toml::node& n) {
  if (auto i = n.value_exact<std::int64_t>()) return double(*i);
  if (auto d = n.value_exact<double>()) return *d;
  return std::nullopt;
}

// A number as TOML text: integers stay integers, floats keep a decimal point (a scene key that
// wants a float accepts either, one that wants an integer does not).
std::string number_text(double v, bool integral) {
  if (integral) return fmt::format("{}", std::llround(v));
  std::string s = fmt::format("{:.12g}", v);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

// A value as short TOML text for --set (numbers with 12 significant digits, not toml++'s 17, so
// 0.0501 stays 0.0501 in names and reports).
std::string text_of(const toml::node& n) {
  if (auto i = n.value_exact<std::int64_t>()) return std::to_string(*i);
  if (auto d = n.value_exact<double>()) return number_text(*d, false);
  if (auto b = n.value_exact<bool>()) return *b ? "true" : "false";
  if (auto str = n.value_exact<std::string>()) return sim::toml_string(*str);
  if (const auto* a = n.as_array()) {
    std::string out = "[";
    for (std::size_t k = 0; k < a->size(); ++k) out += (k ? ", " : "") + text_of(*a->get(k));
    return out + "]";
  }
  std::ostringstream os;  // dates and times: toml++'s own form
  n.visit([&](const auto& v) { os << v; });
  return os.str();
}

double need_number(const Ctx& c, const toml::table& t, const std::string& where, const char* k) {
  const auto* n = t.get(k);
  if (!n) c.fail(where + "." + k, "missing (a range needs from, to and step or count)");
  const auto v = number_of(*n);
  if (!v || !std::isfinite(*v)) c.fail(where + "." + k, "must be a number");
  return *v;
}

// Values of a range: from, from + step, ... up to `to` (inclusive, within a millionth of a
// step), or `count` evenly spaced values from `from` to `to`.
void read_range(const Ctx& c, const toml::table& t, const std::string& where, Axis& a) {
  const double from = need_number(c, t, where, "from"), to = need_number(c, t, where, "to");
  const bool ints = t.get("from")->is_integer() && t.get("to")->is_integer();
  if (t.contains("step") == t.contains("count")) c.fail(where, "a range gives either step or count");
  std::vector<double> v;
  bool integral = ints;
  if (t.contains("step")) {
    const double step = need_number(c, t, where, "step");
    integral = ints && t.get("step")->is_integer();
    if (!(step != 0) || (to - from) / step < 0)
      c.fail(where + ".step", "must be non-zero and point from `from` to `to`");
    const double n = std::floor((to - from) / step + 1e-6);
    if (n > 10000) c.fail(where + ".step", "more than 10,000 values");
    for (long k = 0; k <= long(n); ++k) v.push_back(from + double(k) * step);
  } else {
    const auto* cn = t.get("count");
    const auto count = cn->value_exact<std::int64_t>();
    if (!count || *count < 1 || *count > 10000)
      c.fail(where + ".count", "must be an integer from 1 to 10,000");
    for (std::int64_t k = 0; k < *count; ++k)
      v.push_back(*count == 1 ? from : from + (to - from) * double(k) / double(*count - 1));
    for (double x : v) integral = integral && x == std::round(x);
  }
  for (double x : v) {
    a.values.push_back(number_text(x, integral));
    a.numbers.push_back(x);
  }
}

Axis read_axis(const Ctx& c, const toml::table& t, const std::string& where) {
  only_keys(c, t, where,
            {"key", "values", "from", "to", "step", "count", "label", "group", "role", "plot_values"});
  Axis a;
  const auto key = t["key"].value<std::string>();
  if (!key || key->empty()) c.fail(where + ".key", "missing: the scene key to vary, as --set spells it");
  a.key = *key;
  if (a.key.find('=') != std::string::npos || a.key.front() == '.' || a.key.back() == '.' ||
      a.key.find("..") != std::string::npos)
    c.fail(where + ".key", "\"" + a.key + "\" is not a scene key (a.b.0.c)");
  a.label = t["label"].value_or(a.key.substr(a.key.rfind('.') + 1));
  a.group = t["group"].value_or(std::string());
  const std::string role = t["role"].value_or(std::string());
  if (!role.empty() && role != "seed") c.fail(where + ".role", "\"" + role + "\": the only role is \"seed\"");
  a.seed = role == "seed" || a.key == "seed";
  const bool listed = t.contains("values");
  const bool ranged = t.contains("from") || t.contains("to") || t.contains("step") || t.contains("count");
  if (listed == ranged) c.fail(where, "give either values = [...] or a range (from, to, step or count)");
  if (listed) {
    const auto* arr = t.get("values")->as_array();
    if (!arr || arr->empty()) c.fail(where + ".values", "must be a non-empty array");
    for (const auto& n : *arr) {
      if (n.is_table() || n.is_array_of_tables()) c.fail(where + ".values", "a value cannot be a table");
      a.values.push_back(text_of(n));
      a.numbers.push_back(number_of(n));
    }
  } else {
    read_range(c, t, where, a);
  }
  a.shown = a.values;
  if (const auto* pv = t.get("plot_values")) {
    const auto* arr = pv->as_array();
    if (!arr || arr->size() != a.values.size())
      c.fail(where + ".plot_values",
             fmt::format("must be an array of {} numbers, one per value", a.values.size()));
    for (std::size_t i = 0; i < arr->size(); ++i) {
      a.numbers[i] = number_of(*arr->get(i));
      if (!a.numbers[i]) c.fail(where + ".plot_values", "must be numbers");
      a.shown[i] = text_of(*arr->get(i));
    }
    if (std::set<std::string>(a.shown.begin(), a.shown.end()).size() != a.shown.size())
      c.fail(where + ".plot_values", "a value is given twice");
  }
  if (std::set<std::string>(a.values.begin(), a.values.end()).size() != a.values.size())
    c.fail(where + ".values", "a value is given twice");
  if (a.seed)
    for (std::size_t i = 0; i < a.values.size(); ++i)
      if (!a.numbers[i] || *a.numbers[i] < 0 || *a.numbers[i] != std::round(*a.numbers[i]))
        c.fail(where + ".values", "seeds are non-negative integers, got " + a.values[i]);
  return a;
}

// [set]: nested tables flatten to dotted keys, so `bodies.0.velocity = ...` and
// `"bodies.0.velocity" = ...` both work.
void flatten(const toml::table& t, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table())
      flatten(*sub, key, out);
    else
      out.push_back(key + "=" + text_of(v));
  }
}

void read_analysis(const Ctx& c, const toml::table& t, analysis::AnalysisOptions& o) {
  only_keys(c, t, "analysis", {"damage_threshold", "min_particles"});
  if (const auto* n = t.get("damage_threshold")) {
    const auto v = number_of(*n);
    if (!v || !(*v >= 0 && *v <= 1)) c.fail("analysis.damage_threshold", "must be a number from 0 to 1");
    o.link.damage_threshold = *v;
  }
  if (const auto* n = t.get("min_particles")) {
    const auto v = n->value_exact<std::int64_t>();
    if (!v || *v < 1) c.fail("analysis.min_particles", "must be a positive integer");
    o.min_fragment_particles = std::size_t(*v);
  }
}

void read_zip(const Ctx& c, const toml::node& z, std::vector<Axis>& axes) {
  const auto* arr = z.as_array();
  if (!arr) c.fail("zip", "must be an array of arrays of axis keys, e.g. [[\"a\", \"b\"]]");
  for (std::size_t g = 0; g < arr->size(); ++g) {
    const auto* keys = arr->get(g)->as_array();
    const std::string where = fmt::format("zip[{}]", g);
    if (!keys || keys->size() < 2) c.fail(where, "must list at least two axis keys");
    for (const auto& k : *keys) {
      const auto key = k.value<std::string>();
      if (!key) c.fail(where, "axis keys are strings");
      auto it = std::find_if(axes.begin(), axes.end(), [&](const Axis& a) { return a.key == *key; });
      if (it == axes.end()) c.fail(where, "\"" + *key + "\" is not the key of an axis");
      if (!it->group.empty()) c.fail(where, "axis \"" + *key + "\" is zipped twice");
      it->group = fmt::format("zip{}", g);
    }
  }
}

void check_axes(const Ctx& c, const std::vector<Axis>& axes) {
  std::set<std::string> keys;
  std::map<std::string, const Axis*> group_first;
  int seeds = 0;
  for (const auto& a : axes) {
    if (!keys.insert(a.key).second) c.fail("axes", "key \"" + a.key + "\" is varied twice");
    if (a.seed && ++seeds > 1) c.fail("axes", "more than one seed axis");
    if (a.group.empty()) continue;
    if (a.seed)
      c.fail("axes",
             "the seed axis \"" + a.key + "\" cannot be zipped: it is what the statistics average over");
    auto [it, fresh] = group_first.emplace(a.group, &a);
    if (!fresh && it->second->values.size() != a.values.size())
      c.fail("axes", fmt::format("zipped axes \"{}\" ({} values) and \"{}\" ({} values) differ in length",
                                 it->second->key, it->second->values.size(), a.key, a.values.size()));
  }
  for (const auto& [g, first] : group_first)
    if (std::count_if(axes.begin(), axes.end(), [&](const Axis& a) { return a.group == g; }) < 2)
      c.fail("axes", "group \"" + g + "\" holds only axis \"" + first->key + "\"; zip needs two");
}

}  // namespace

const Axis* StudyFile::seed_axis() const {
  for (const auto& a : axes)
    if (a.seed) return &a;
  return nullptr;
}

StudyFile parse_study_file(const std::string& text, const fs::path& file) {
  const Ctx c{file.string()};
  toml::table root;
  try {
    root = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    const auto& at = e.source().begin;
    c.fail(fmt::format("line {}, column {}", at.line, at.column),
           "TOML syntax error: " + std::string(e.description()));
  }
  only_keys(c, root, "", {"base", "out", "axes", "zip", "set", "analysis"});
  StudyFile s;
  s.file = file;
  const fs::path dir = file.parent_path();
  const auto base = root["base"].value<std::string>();
  if (!base || base->empty()) c.fail("base", "missing: the base scene file (relative to the study file)");
  s.base = (fs::path(*base).is_absolute() ? fs::path(*base) : dir / *base).lexically_normal();
  if (root.contains("out") && !root["out"].is_string()) c.fail("out", "must be a string (a folder)");
  const std::string out = root["out"].value_or(file.stem().string());
  s.out = (fs::path(out).is_absolute() ? fs::path(out) : dir / out).lexically_normal();

  const auto* axes = root.get("axes");
  if (!axes || !axes->is_array_of_tables() || axes->as_array()->empty())
    c.fail("axes", "missing: at least one [[axes]] table");
  for (std::size_t i = 0; i < axes->as_array()->size(); ++i)
    s.axes.push_back(read_axis(c, *axes->as_array()->get(i)->as_table(), fmt::format("axes[{}]", i)));
  if (const auto* z = root.get("zip")) read_zip(c, *z, s.axes);
  check_axes(c, s.axes);

  if (const auto* set = root.get("set")) {
    if (!set->is_table()) c.fail("set", "must be a table of scene keys");
    flatten(*set->as_table(), "", s.overrides);
  }
  if (const auto* a = root.get("analysis")) {
    if (!a->is_table()) c.fail("analysis", "must be a table");
    read_analysis(c, *a->as_table(), s.analysis);
  }
  return s;
}

StudyFile read_study_file(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw StudyFileError(file.string(), "(file)", "cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_study_file(text.str(), file);
}

}  // namespace study
