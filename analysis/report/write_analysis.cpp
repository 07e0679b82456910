#include "analysis/report/write_analysis.hpp"

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "analysis/report/analysis_plots.hpp"
#include "analysis/report/fragments_csv.hpp"
#include "analysis/report/report_md.hpp"
#include "analysis/report/summary_json.hpp"

namespace analysis {
namespace {

std::ofstream open(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out)
    throw std::filesystem::filesystem_error("cannot write", path,
                                            std::error_code(errno, std::generic_category()));
  return out;
}

}  // namespace

void write_analysis(const ParticleSet& p, const AnalysisResult& r, const std::filesystem::path& dir,
                    const WriteOptions& options) {
  std::filesystem::create_directories(dir);
  open(dir / "summary.json") << summary_json(r).dump(2) << "\n";
  auto csv = open(dir / "fragments.csv");
  write_fragments_csv(csv, r);
  const auto plots = options.plots ? write_analysis_plots(p, r, dir) : std::vector<PlotFile>{};
  auto md = open(dir / "report.md");
  write_report_md(md, r, plots);
}

}  // namespace analysis
