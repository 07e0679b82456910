#include "study/run_study.hpp"

#include <fmt/format.h>

#include "analysis/io/input_error.hpp"
#include "analysis/report/study_report.hpp"
#include "sim/run.hpp"

namespace study {
namespace {

analysis::StudyInputs inputs_of(const StudyFile& s, const CasePlan& plan, const std::vector<CaseRun>& runs,
                                const StudyOptions& o) {
  analysis::StudyInputs in;
  in.study_file = s.file.string();
  in.base_scene = s.base.string();
  in.version = sim::version_string();
  in.command = o.command;
  in.overrides = s.overrides;
  for (const auto& a : s.axes)
    in.axes.push_back({a.key, a.label, a.values, a.numbers, a.group, a.seed, a.resolution(), a.shown});
  for (const auto& p : plan.points) in.points.push_back({p.name, p.index, p.cases});
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const auto& r = runs[i];
    analysis::StudyCaseInfo c{plan.cases[i].name, plan.cases[i].point, to_string(r.status),
                              r.message,          r.wall_seconds,      std::nullopt};
    if (r.usable()) {
      try {
        c.measure = analysis::measure_study_run(r.h5.string(), s.analysis);
      } catch (const analysis::InputError& e) {
        c.status = "failed";
        c.message = std::string("cannot analyse the run: ") + e.what();
      }
    }
    in.cases.push_back(std::move(c));
  }
  return in;
}

}  // namespace

StudyOutcome run_study(const StudyOptions& o) {
  StudyFile s = read_study_file(o.file);
  if (o.out) s.out = *o.out;
  StudyOutcome r;
  r.plan = expand_cases(s);
  const auto scenes = load_case_scenes(s, r.plan);  // every case valid before any run
  auto say = [&](const std::string& line) {
    if (o.log) o.log(line);
  };
  if (o.dry_run) return r;
  say(fmt::format("{} cases ({} points x {} seeds) into {}, {} at a time", r.plan.cases.size(),
                  r.plan.points.size(), s.seed_axis() ? s.seed_axis()->values.size() : 1, s.out.string(),
                  o.jobs));
  r.runs = run_cases(s, r.plan, scenes, {o.binary, o.jobs, o.log});
  for (const auto& c : r.runs)
    ++(c.status == CaseStatus::kMade      ? r.made
       : c.status == CaseStatus::kReused  ? r.reused
       : c.status == CaseStatus::kStopped ? r.stopped
                                          : r.failed);
  if (r.made + r.reused == 0)
    throw std::runtime_error("no case completed (see the run.log in each case folder)");
  say("analysing the runs");
  const auto in = inputs_of(s, r.plan, r.runs, o);
  analysis::write_study(s.out, in, o.plots);
  r.report = s.out / "study.md";
  return r;
}

}  // namespace study
