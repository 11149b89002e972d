// The subcommands on specs and their outputs (run, deps, validate, index, report) and what every
// subcommand shares.
#include "pipeline/cli/commands.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <set>
#include <stdexcept>

#include "core/ensemble/distributed.hpp"
#include "core/ensemble/kernel.hpp"
#include "core/ensemble/thread_pool.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/encoder_log.hpp"
#include "core/io/utf8.hpp"
#include "core/model/expression.hpp"
#include "pipeline/cli/make_rules.hpp"
#include "pipeline/cli/runner.hpp"
#include "pipeline/kinds/registry.hpp"
#include "pipeline/spec/profile.hpp"
#include "pipeline/spec/schema.hpp"
#include "pipeline/spec/spec_docs.hpp"
#include "reports/index.hpp"
#include "reports/report.hpp"

namespace magpend::cli {
namespace {

// Where each subcommand's options write (the defaults are the options' defaults).
struct RunArgs {
  std::vector<std::string> files;
  std::string out_dir = "build/out";
  bool quiet = false;
  std::string profile = "full";
  int threads = 0;
};

// Runs estimated above these say so before they start.
constexpr double kAnnouncedSteps = 1e10, kAnnouncedBytes = 1024.0 * 1024.0 * 1024.0;

int RunSpecs(const RunArgs& o) {
  if (o.threads == 0 && ThreadsFromEnvironment() < 0) {
    std::cerr << "magpend run: MAGPEND_THREADS must be a positive integer (got '"
              << std::getenv("MAGPEND_THREADS") << "')\n";
    return kBadInput;
  }
  SetDefaultThreads(o.threads);
  if (!IsValidUtf8(o.out_dir)) {
    std::cerr << "magpend run: --out: the folder name is not valid UTF-8 (it is written into "
                 "result.json)\n";
    return kBadInput;
  }
  std::vector<ExperimentSpec> specs;
  if (!LoadAll(o.files, &specs)) return kBadInput;
  for (auto& s : specs) ApplyProfile(o.profile, &s, nullptr);
  // Specs read other experiments' outputs (composite panels, fits' logs, from_fit): run what they
  // read first.
  std::string cycle;  // none: LoadAll refused a cycle
  specs = OrderByDependencies(std::move(specs), &cycle);
  // Each spec fails alone: whatever goes wrong in one (a bad log, an exception, an output that
  // cannot be written) is its failure, reported, and the others still run. The exit status is 2
  // when any failed for an input, else 1 when any failed.
  int failed = 0, bad_input = 0;
  // Under MPI every rank runs every spec in step (core/ensemble/distributed.hpp): the tiles of
  // sweeps are spread over the ranks; only rank 0 writes.
  cluster::SetDistributing(true);
  // One SIMD target on every rank (rank 0's), so that a tile's bits do not depend on the host
  // that computed it (AVX-512 and AVX2 can differ in the last bits; kernel.hpp).
  if (cluster::Size() > 1) {
    const std::string target = cluster::TextFromRankZero(EnsembleTarget());
    if (cluster::MinOverRanks(ForceEnsembleTarget(target) ? 1 : 0) == 0) {
      std::cerr << "magpend run: a rank of this job cannot run rank 0's SIMD target " << target
                << " (its CPU lacks it): run the job on one kind of node\n";
      return kComputationFailed;
    }
  }
  for (const auto& s : specs) {
    const Cost cost = EstimateSpecCost(s);
    if (!o.quiet && (cost.steps > kAnnouncedSteps || cost.bytes > kAnnouncedBytes))
      std::cerr << s.id << ": estimated " << DescribeCost(cost) << std::endl;
    RunOutcome outcome;
    try {
      outcome = RunExperiment(s, o.out_dir);
    } catch (const std::exception& e) {  // not even the failed result.json could be written
      outcome.ok = false;
      outcome.message = e.what();
      outcome.directory = std::filesystem::path(o.out_dir) / s.id;
    }
    // Rank 0's outcome is the spec's (its files are what later specs read), and no rank starts
    // the next spec before rank 0 has written this one's.
    const int code = cluster::FromRankZero(outcome.ok ? 0 : outcome.bad_input ? 2 : 1);
    outcome.ok = code == 0;
    outcome.bad_input = code == 2;
    cluster::Barrier();
    if (!outcome.ok) ++failed, bad_input += outcome.bad_input;
    if (!outcome.ok)
      std::cerr << s.id << ": FAILED" << (outcome.bad_input ? " (bad input)" : "") << ": "
                << outcome.message << "\n";
    else if (!o.quiet)  // flushed per spec: a long run (minutes of sweeps) shows its progress
      std::cout << s.id << ": ok -> " << (outcome.directory / "result.json").string() << std::endl;
  }
  if (failed > 1 || (failed == 1 && specs.size() > 1))
    std::cerr << "magpend run: " << failed << " of " << specs.size() << " specs failed\n";
  return bad_input ? kBadInput : failed ? kComputationFailed : kOk;
}

struct DepsArgs {
  std::vector<std::string> files;
  std::string out_dir = "build/out", profile = "full", makefile, binary;
};

int WriteDeps(const DepsArgs& o, const std::string& self) {
  std::vector<ExperimentSpec> specs;
  if (!LoadAll(o.files, &specs)) return kBadInput;
  std::string why;
  const std::string mk =
      MakeRules(specs, o.files, o.out_dir, o.profile, o.binary.empty() ? self : o.binary, &why);
  if (mk.empty()) {
    std::cerr << "magpend deps: " << why << "\n";
    return kBadInput;
  }
  std::string old;
  try {
    old = ReadFile(o.makefile);
  } catch (const std::exception&) {
  }
  if (old != mk) WriteFileAtomically(o.makefile, mk);
  return kOk;
}

struct ReportArgs {
  std::string out_dir = "build/out", report_dir = "build/report";
  bool no_pdf = false;
};

int WriteReportPages(const ReportArgs& o) {
  const ReportSummary s = WriteReport(
      {.out_dir = o.out_dir, .report_dir = o.report_dir, .pdf = !o.no_pdf, .roles = ReportRoles()});
  std::cout << o.report_dir << "/index.html: " << s.experiments << " experiments, " << s.failed
            << " failed, " << s.missing << " missing, " << s.claims << " of 12 claims computed";
  if (!o.no_pdf) std::cout << "; report.pdf: " << s.pdf_pages << " pages";
  std::cout << "\n";
  // A number the report's sentences do not read is missing from its prose (scripts/check-report
  // fails on a page that shows an evidence key).
  for (const std::string& k : s.unread)
    std::cerr << "warning: evidence without a sentence: " << k << "\n";
  return s.failed || s.missing ? kComputationFailed : kOk;
}

}  // namespace

Command AddRunCommand(CLI::App& app) {
  auto o = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand(
      "run", "Run experiment specs; write <out>/<id>/result.json and data/*.csv");
  run->add_option("specs", o->files, "spec files (YAML)")
      ->type_name("SPEC")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("--out", o->out_dir, "output folder")->type_name("DIR")->capture_default_str();
  run->add_flag("-q,--quiet", o->quiet, "print only failures");
  run->add_option("--profile", o->profile, "full, or quick: every spec at reduced resolution")
      ->check(CLI::IsMember(ProfileNames()))
      ->capture_default_str();
  run->add_option("--threads", o->threads,
                  "worker threads of each run (default 0: MAGPEND_THREADS, else every core)")
      ->check(CLI::Range(0, 4096))
      ->capture_default_str();
  return {run, [o] { return RunSpecs(*o); }};
}

Command AddDepsCommand(CLI::App& app, const std::string& self) {
  auto o = std::make_shared<DepsArgs>();
  CLI::App* deps = app.add_subcommand(
      "deps", "Write a makefile that reruns each spec when it, its inputs or magpend change");
  deps->add_option("specs", o->files, "spec files (YAML)")
      ->type_name("SPEC")
      ->required()
      ->check(CLI::ExistingFile);
  deps->add_option("--out", o->out_dir, "output folder of the runs")
      ->type_name("DIR")
      ->capture_default_str();
  deps->add_option("--profile", o->profile, "profile of the runs")
      ->check(CLI::IsMember(ProfileNames()))
      ->capture_default_str();
  deps->add_option("--makefile", o->makefile, "file to write (rewritten only when it changes)")
      ->type_name("FILE")
      ->required();
  deps->add_option("--magpend", o->binary, "the binary the rules run (default: this one)")
      ->type_name("FILE");
  return {deps, [o, self] { return WriteDeps(*o, self); }};
}

Command AddValidateCommand(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* validate = app.add_subcommand("validate", "Check specs without running them");
  validate->add_option("specs", *files, "spec files (YAML)")
      ->type_name("SPEC")
      ->required()
      ->check(CLI::ExistingFile);
  return {validate, [files] {
            std::vector<ExperimentSpec> specs;
            if (!LoadAll(*files, &specs)) return kBadInput;
            for (const auto& s : specs)
              std::cout << s.source_file.string() << ": ok (" << s.id << "; estimated "
                        << DescribeCost(EstimateSpecCost(s)) << ValidateNotes(s, specs) << ")\n";
            return kOk;
          }};
}

Command AddSchemaCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto docs = std::make_shared<std::string>();
  CLI::App* schema = app.add_subcommand(
      "schema",
      "Print the JSON Schema of specs, or write it with those of result.json and "
      "manifest.json into a folder, and the spec reference page");
  schema
      ->add_option("--out", *dir,
                   "folder for spec.schema.json, result.schema.json and manifest.schema.json "
                   "(the repository keeps them in schemas/)")
      ->type_name("DIR");
  schema
      ->add_option("--docs", *docs,
                   "file for the reference of every spec key, in Markdown (the repository "
                   "keeps it as docs/specs.md)")
      ->type_name("FILE");
  return {schema, [dir, docs] {
            if (dir->empty() && docs->empty()) {
              std::cout << SpecSchema().dump(2) << "\n";
              return kOk;
            }
            if (!dir->empty()) {
              const std::filesystem::path d(*dir);
              WriteFileAtomically(d / "spec.schema.json", SpecSchema().dump(2) + "\n");
              WriteFileAtomically(d / "result.schema.json", ResultSchema().dump(2) + "\n");
              WriteFileAtomically(d / "manifest.schema.json", ManifestSchema().dump(2) + "\n");
              std::cout << *dir << ": spec.schema.json, result.schema.json, manifest.schema.json\n";
            }
            if (!docs->empty()) {
              WriteFileAtomically(*docs, SpecReferenceMarkdown());
              std::cout << *docs << ": the spec reference\n";
            }
            return kOk;
          }};
}

Command AddIndexCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>("build/out");
  CLI::App* index = app.add_subcommand(
      "index", "Write <dir>/index.json and index.html from the results in <dir>");
  index->add_option("dir", *dir, "output folder")->type_name("DIR")->capture_default_str();
  return {index, [dir] {
            const IndexSummary s = WriteIndex(*dir);
            std::cout << *dir << "/index.json: " << s.experiments << " experiments, " << s.failed
                      << " failed, " << s.incomplete << " incomplete\n";
            return s.failed || s.incomplete ? kComputationFailed : kOk;
          }};
}

Command AddReportCommand(CLI::App& app) {
  auto o = std::make_shared<ReportArgs>();
  CLI::App* report = app.add_subcommand(
      "report", "Write the report (index.html, report.pdf, manifest.json) from the results");
  // Input and output named as such; --out (what `run` calls the folder it writes) is accepted
  // for the input too.
  report
      ->add_option("--results,--out", o->out_dir,
                   "input: the folder of the runs' results (what `magpend run --out` wrote)")
      ->type_name("DIR")
      ->capture_default_str();
  report->add_option("--report", o->report_dir, "output: the report folder to write")
      ->type_name("DIR")
      ->capture_default_str();
  report->add_flag("--no-pdf", o->no_pdf, "skip report.pdf");
  return {report, [o] { return WriteReportPages(*o); }};
}

int RunAction(const std::function<int()>& action) {
  try {
    return action();
  } catch (const CLI::ValidationError& e) {
    std::cerr << "magpend: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "magpend: " << e.what() << "\n";
    return kBadInput;
  } catch (const LogError& e) {
    std::cerr << "magpend: " << e.what() << "\n";
    return kBadInput;
  } catch (const FileError& e) {
    std::cerr << "magpend: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "magpend: " << e.what() << "\n";
    return kComputationFailed;
  }
}

bool LoadAll(const std::vector<std::string>& files, std::vector<ExperimentSpec>* specs) {
  bool ok = true;
  std::set<std::string> ids;
  for (const auto& f : files) {
    try {
      specs->push_back(LoadSpec(f));
      if (!ids.insert(specs->back().id).second) {
        std::cerr << f << ": id: '" << specs->back().id
                  << "' is used by another spec of this run\n";
        ok = false;
      }
    } catch (const std::runtime_error& e) {  // SpecError (all diagnostics) or FileError
      std::cerr << e.what() << "\n";
      ok = false;
    }
  }
  // What the specs given together say of each other: a cycle, and an `over` experiment that
  // does not write what the figure draws beneath it. References to specs not given are checked
  // when they run (ValidateNotes says so).
  std::string cycle;
  (void)OrderByDependencies(*specs, &cycle);
  if (!cycle.empty()) {
    std::cerr << "magpend: specs depend on each other in a cycle: " << cycle
              << " (each reads another's result: none of them can run first)\n";
    ok = false;
  }
  for (const ExperimentSpec& s : *specs) {
    const std::string over = DrawnOver(s.analysis);
    if (over.empty()) continue;
    for (const ExperimentSpec& o : *specs) {
      if (o.id != over) continue;
      const std::vector<std::string> wanted = DrawnOverTables(s.analysis);
      bool writes = false;
      for (const TableSchema& t : AnalysisTables(o.analysis))
        writes = writes || std::find(wanted.begin(), wanted.end(), t.name) != wanted.end();
      if (!writes) {
        std::string names;
        for (const std::string& w : wanted) names += (names.empty() ? "" : " or ") + w;
        std::cerr << s.source_file.string() << ": analysis.over: '" << over << "' is a "
                  << AnalysisKindName(o.analysis) << ", which writes no " << names
                  << " table to draw beneath this " << AnalysisKindName(s.analysis) << "\n";
        ok = false;
      }
    }
  }
  return ok;
}

std::string ValidateNotes(const ExperimentSpec& spec, const std::vector<ExperimentSpec>& given) {
  std::string missing;
  for (const std::string& id : SpecDependencies(spec)) {
    bool found = false;
    for (const ExperimentSpec& g : given) found = found || g.id == id;
    if (!found) missing += (missing.empty() ? "" : ", ") + id;
  }
  if (missing.empty()) return "";
  return "; reads " + missing +
         ", not among the specs given: checked when it runs (give them too to check them now)";
}

double ParseNumber(const std::string& option, const std::string& text) {
  try {
    return EvaluateExpression(text);
  } catch (const ExpressionError& e) {
    throw CLI::ValidationError(option, e.what());
  }
}

namespace {

// The transform of AddNumber / AddWhole: the expression's value as text CLI11 converts back
// exactly (17 significant digits), or the error.
CLI::Validator ExpressionValue(bool whole) {
  return CLI::Validator(
      [whole](std::string& text) -> std::string {
        double x = 0.0;
        try {
          x = EvaluateExpression(text);
        } catch (const ExpressionError& e) {
          return e.what();
        }
        if (whole) {
          if (!(x > -1e9 && x < 1e9 && static_cast<double>(static_cast<int>(x)) == x))
            return std::string("expected a whole number, got ").append(text);
          text = std::to_string(static_cast<int>(x));
        } else {
          char buffer[32];
          std::snprintf(buffer, sizeof buffer, "%.17g", x);
          text = buffer;
        }
        return "";
      },
      "", whole ? "WHOLE_EXPRESSION" : "EXPRESSION");
}

}  // namespace

CLI::Option* AddNumber(CLI::App* app, const std::string& name, double* value,
                       const std::string& help) {
  return app->add_option(name, *value, help)->transform(ExpressionValue(false));
}

CLI::Option* AddWhole(CLI::App* app, const std::string& name, int* value, const std::string& help) {
  return app->add_option(name, *value, help)->transform(ExpressionValue(true));
}

CLI::Option* AddNumbers(CLI::App* app, const std::string& name, std::vector<double>* values,
                        const std::string& help) {
  return app->add_option(name, *values, help)->delimiter(',')->transform(ExpressionValue(false));
}

std::array<double, 2> NumberPair(const std::string& option, const std::vector<double>& values,
                                 const std::string& example) {
  if (values.size() != 2)
    throw CLI::ValidationError(option, std::string("expected ").append(example));
  return {values[0], values[1]};
}

void ParseOverrides(const std::vector<std::string>& entries,
                    std::map<std::string, double>* overrides) {
  for (const auto& kv : entries) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos)
      throw CLI::ValidationError("--set", "expected key=value, got '" + kv + "'");
    (*overrides)[kv.substr(0, eq)] = ParseNumber("--set", kv.substr(eq + 1));
  }
}

}  // namespace magpend::cli
