#include "section/SectionOutput.hpp"

#include <cstdio>
#include <filesystem>
#include <numbers>
#include <stdexcept>

namespace tether::structure {
namespace {

// Opens `path` for writing, its folder created; throws naming `what` if it cannot.
void openOutput(std::ofstream& out, const std::string& path, const char* what) {
  const std::filesystem::path p(path);
  if (p.has_parent_path())
    std::filesystem::create_directories(p.parent_path());
  out.open(path);
  if (!out)
    throw std::runtime_error(path + ": cannot write the " + what);
}

} // namespace

SectionCsv::SectionCsv(const std::string& path) {
  openOutput(out_, path, "CSV output");
  out_ << "t,h,alpha,h_dot,alpha_dot,L,M_ea\n";
  out_.precision(12);
}

std::string forcedRecordPath(const std::string& csvPath) {
  return (std::filesystem::path(csvPath).parent_path() / "forced-motion.csv").string();
}

SectionForcedRecord::SectionForcedRecord(const std::string& path, const TypicalSection& section)
    : path_(path) {
  openOutput(out_, path, "forced-motion record");
  out_.precision(17); // the structure a flutter model is built with: every digit
  const SecondOrderSystem system = section.system();
  const std::pair<const char*, const SparseMatrix*> matrices[] = {
      {"mass_matrix", &system.mass},
      {"stiffness_matrix", &system.stiffness},
      {"damping_matrix", &system.damping}};
  for (const auto& [name, matrix] : matrices) {
    const Eigen::MatrixXd dense(*matrix);
    out_ << "# " << name << ':';
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        out_ << ' ' << dense(i, j);
    out_ << '\n';
  }
  out_ << "# q = (h [m] positive down, alpha [rad] nose-up); Q = (-L, M_ea) per unit span\n"
       << "time,qh,qalpha,Qh,Qalpha\n";
}

void SectionForcedRecord::write(double t, double h, double alpha, double lift, double moment) {
  char line[160];
  std::snprintf(line, sizeof line, "%.15g,%.12e,%.12e,%.12e,%.12e\n", t, h, alpha, -lift, moment);
  out_ << line << std::flush; // a run cut short keeps what it computed
}

void SectionCsv::write(const SectionRun& run) {
  write(run.time(), run.displacement()[0], run.displacement()[1], run.velocity()[0],
        run.velocity()[1], run.lift(), run.moment());
}

void SectionCsv::write(double t, double h, double alpha, double hDot, double alphaDot, double lift,
                       double moment) {
  out_ << t << ',' << h << ',' << alpha << ',' << hDot << ',' << alphaDot << ',' << lift << ','
       << moment << '\n';
}

void printProgress(std::ostream& log, const SectionRun& run, int totalSteps) {
  char line[256];
  std::snprintf(line, sizeof line,
                "step %d%s  t = %.5f s  h = %+.6e m  alpha = %+.6f deg  L = %+.5e N/m  "
                "M_ea = %+.5e N m/m%s",
                run.step(), totalSteps > 0 ? ("/" + std::to_string(totalSteps)).c_str() : "",
                run.time(), run.displacement()[0], run.displacement()[1] * 180.0 / std::numbers::pi,
                run.lift(), run.moment(), run.forced() ? "  [forced]" : "");
  log << line << '\n';
}

void printSummary(std::ostream& log, const SectionRun& run) {
  const TypicalSection& s = run.section();
  const SectionProperties& p = s.properties();
  const auto omega = s.naturalFrequencies();
  char line[512];
  std::snprintf(line, sizeof line,
                "typical section: m = %.6g kg/m, S_alpha = %.6g kg m/m, I_alpha = %.6g kg m²/m, "
                "K_h = %.6g N/m², K_alpha = %.6g N m/m\n"
                "  uncoupled omega_h = %.6g rad/s, omega_alpha = %.6g rad/s; coupled %.6g and "
                "%.6g rad/s; x_ea = %.6g m; dt = %.6g s",
                p.mass, p.staticMoment, p.inertia, p.plungeStiffness, p.pitchStiffness,
                s.plungeFrequency(), s.pitchFrequency(), omega[0], omega[1], s.elasticAxisX(),
                run.dt());
  log << line << '\n';
  if (run.releaseStep() > 0)
    log << "  forced motion for " << run.releaseStep()
        << " steps, released at t = " << run.releaseStep() * run.dt() << " s\n";
}

} // namespace tether::structure
