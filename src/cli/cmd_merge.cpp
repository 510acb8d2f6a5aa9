// ocmb merge SHARD.json… [--format json|yaml|text|csv] [-o OUT]: shard outputs of one
// scan (or one reliability run, docs/reliability.md) combined into exactly the
// report of the unsharded run.
#include "cli/commands.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/load/file_text.hpp"
#include "ocmb/io/report/reliability_report.hpp"
#include "ocmb/io/report/report.hpp"
#include "ocmb/io/report/scan_report.hpp"

namespace ocmb::cli {

void RegisterMerge(CLI::App& app, int& exit_code) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto format = std::make_shared<std::string>("json");
  auto output = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("merge", "Combine the JSON outputs of 'ocmb scan --shard I/N' (or 'ocmb reliability --shard I/N') into one report");
  cmd->add_option("SHARD", *files, "the shards' JSON reports, all N of them, any order")->required();
  cmd->add_option("--format", *format, "report format")->check(CLI::IsMember({"text", "csv", "json", "yaml"}));
  cmd->add_option("-o,--output", *output, "write to this file instead of standard output");
  cmd->callback([files, format, output, &exit_code] {
    std::vector<nlohmann::ordered_json> shards;
    for (const std::string& f : *files)
      shards.push_back(io::ParseJson(io::ReadFileText(f), io::DisplayName(f),
                                     "; a shard is what 'ocmb scan FILE --shard I/N --format json' writes"));
    const bool reliability = !shards.empty() && shards[0].value("format", "") == "ocmb-reliability";
    if (reliability && *format == "csv")
      throw InputError("merge: reliability shards merge into json, yaml or text", "command line");
    const nlohmann::ordered_json merged =
        reliability ? io::MergeReliabilityReports(shards, *files) : io::MergeScanReports(shards, *files);
    Output out(*output);
    if (*format == "json") out.stream() << merged.dump(2) << "\n";
    else if (reliability && *format == "yaml") io::WriteYaml(merged, out.stream());
    else if (reliability) io::WriteReliabilityText(merged, out.stream());
    else if (*format == "yaml") io::WriteYaml(merged, out.stream());
    else if (*format == "csv") io::WriteScanCsv(merged, out.stream());
    else io::WriteScanText(merged, out.stream());
    out.Close();
    exit_code = kOk;
  });
}

}  // namespace ocmb::cli
