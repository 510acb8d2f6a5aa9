// ocmb diff A.json B.json [--rtol R] [--atol A] [--strict-margins]: compares two
// reports of one kind by what the mathematics fixes (include/ocmb/io/report/diff.hpp).
// Exit 0 same, 1 different, 2 unreadable or of different kinds.
#include "ocmb/io/report/diff.hpp"

#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "ocmb/error.hpp"

namespace ocmb::cli {

namespace {
struct DiffArgs {
  std::string a, b;
  io::DiffOptions options;
};

std::string Tolerances(const io::DiffOptions& o) {
  std::ostringstream s;
  s << "rtol " << o.rtol << ", atol " << o.atol;
  return s.str();
}
}  // namespace

void RegisterDiff(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<DiffArgs>();
  CLI::App* cmd = app.add_subcommand(
      "diff",
      "Compare two JSON reports of 'ocmb analyze' by what the mathematics fixes: counts, verdicts, "
      "DOF, semi-axes, projectors onto T's, Jbar's and the ellipsoid axes' spans (any orthonormal "
      "basis of T and Jbar, any sign of a direction is the same); exit 0 same, 1 different");
  cmd->add_option("A", args->a, "the approved (golden) report; '-' reads standard input")->required();
  cmd->add_option("B", args->b, "the report to check; '-' reads standard input")->required();
  cmd->add_option("--rtol", args->options.rtol, "relative tolerance of numbers (default 1e-8)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--atol", args->options.atol, "absolute tolerance of numbers, report units (default 1e-10)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--strict-margins", args->options.strict_margins,
                "also compare 'method' and the rank margins of decisions made on different matrices "
                "(by default a fast and a dense report of one case are the same)");
  cmd->callback([args, &exit_code] {
    if (args->a == "-" && args->b == "-")
      throw InputError("only one of A and B can be '-' (standard input)", "command line");
    const nlohmann::ordered_json a = io::ReadReportFile(args->a), b = io::ReadReportFile(args->b);
    if (a["format"] != b["format"])
      throw InputError("different report kinds: A is " + a["format"].get<std::string>() + ", B is " +
                           b["format"].get<std::string>() +
                           "; diff compares two reports of one kind (two of 'ocmb analyze --format json', or "
                           "two of 'ocmb scan --format json')",
                       "command line");
    const std::vector<io::Difference> differences = io::DiffReports(a, b, args->options);
    for (const io::Difference& d : differences) std::cout << d.ToString() << "\n";
    if (differences.empty())
      std::cout << "same (" << Tolerances(args->options) << ")\n";
    else
      std::cout << "different: " << differences.size() << " difference(s) (" << Tolerances(args->options)
                << ")\n";
    std::cout.flush();
    exit_code = differences.empty() ? kOk : kCheckFailed;
  });
}

}  // namespace ocmb::cli
