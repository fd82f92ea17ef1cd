#include "vservo/runner/run_outputs.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>

#include "vservo/runner/run_log.hpp"

namespace vservo::runner {

namespace {

void write_text(const std::string& path, const std::function<void(std::ostream&)>& body) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  body(out);
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace

void write_run_outputs(const std::string& dir, const std::vector<IterationRecord>& records, const RunSummary& summary,
                       const RunPictures& pictures, bool plots) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create the output folder: " + ec.message());
  const std::filesystem::path d(dir);
  write_text((d / "log.csv").string(), [&](std::ostream& out) { write_run_csv(records, pictures.names, out); });
  write_text((d / "summary.json").string(), [&](std::ostream& out) { write_summary_json(summary, out); });
  if (plots) write_run_plots(records, pictures, dir);
}

}  // namespace vservo::runner
