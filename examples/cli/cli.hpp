// The gaitkin command's option vocabulary on CLI11: one definition of every option that several
// subcommands take (-o/--out, --subject, --static, --prefix, --threads, --walking, the low-pass
// filter and gap filling), the validators (numbers, choices, input files, output names) and the
// help layout shared by the program and every subcommand.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "usage_error.hpp"

namespace gaitkin::cli {

/// A subcommand as main() sees it: its CLI11 app and what runs it after a successful parse.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// The help layout of every app: "usage: SYNOPSIS", the explanation, then the positionals and
/// the options (each with its explanation) as CLI11 lists them.
class HelpFormatter : public CLI::Formatter {
 public:
  HelpFormatter();
  std::string make_help(const CLI::App* app, std::string name,
                        CLI::AppFormatMode mode) const override;
};

/// The top-level app, `gaitkin`, with --help and --version.
void setup_main_app(CLI::App& app);

/// Adds subcommand `name` to `parent`: `summary` is its line in gaitkin --help, `synopsis`
/// follows "usage: " in its own --help and `text` explains it there.
CLI::App* add_command(CLI::App& parent, const std::string& name, const std::string& summary,
                      const std::string& synopsis, const std::string& text);

// ---- validators (messages say what was expected and what came) ----------------------------

/// One of `choices`: "expected one of a, b, got 'c'".
CLI::Validator one_of(std::vector<std::string> choices);
/// A whole number in [lo, hi].
CLI::Validator whole_number(long lo, long hi);
/// A finite number greater than zero.
CLI::Validator positive_number();
/// A finite number.
CLI::Validator finite_number();
/// An existing file (not a folder).
CLI::Validator existing_file();
/// An existing folder.
CLI::Validator existing_folder();
/// An output name: '-' when `dash` (standard output), else a name whose extension is one of
/// `extensions` (none: any) in an existing, writable folder.
CLI::Validator output_path(std::vector<std::string> extensions, bool dash);

// ---- shared options ----------------------------------------------------------------------

/// A required input file positional NAME.
CLI::Option* add_input(CLI::App* app, const std::string& name, std::string& into,
                       const std::string& help);
/// -o/--out FILE: `type` is what the help shows (e.g. "angles.csv|angles.c3d|-").
CLI::Option* add_out(CLI::App* app, std::string& into, const std::string& type,
                     const std::string& help, std::vector<std::string> extensions, bool dash);
/// --subject SUBJECT.vsk|json|c3d.
CLI::Option* add_subject(CLI::App* app, std::string& into);
/// --static STATIC.c3d.
CLI::Option* add_static(CLI::App* app, std::string& into, const std::string& help);
/// --prefix SUBJECT:.
CLI::Option* add_prefix(CLI::App* app, std::string& into);
/// --up +X|-X|+Y|-Y|+Z|-Z: the lab's vertical ([lab] up in --config).
CLI::Option* add_up(CLI::App* app, std::string& into);
/// --threads N (1 to 256).
CLI::Option* add_threads(CLI::App* app, int& into);
/// --walking toward|away.
CLI::Option* add_walking(CLI::App* app, std::string& into, const std::string& help);
/// --cutoff HZ and --order N of the zero-phase Butterworth filter.
void add_lowpass(CLI::App* app, double& cutoff_hz, int& order, bool cutoff_required,
                 const std::string& group);
/// --fill-gaps MAXFRAMES.
CLI::Option* add_fill_gaps(CLI::App* app, long& into, const std::string& group);
/// --smooth [auto|WEIGHT] (an optional value: "auto" when given alone, empty when not given);
/// the value is checked by check_smooth_value().
CLI::Option* add_smooth(CLI::App* app, std::string& into, const std::string& help);

// ---- the pipeline file -------------------------------------------------------------------

/// One key a pipeline file may hold: `section`, `key` (= the option's long name, without --).
struct PipelineKey {
  const char* section;
  const char* key;
};
/// The keys of a pipeline file, in the order docs/cli.md lists them.
const std::vector<PipelineKey>& pipeline_keys();

/// --config FILE on `app`: reads the INI pipeline file (pipeline_keys() in their sections)
/// and gives every key whose option the command line did not set the file's value, which then
/// goes through the option's own validator. An unknown section or key, a key outside a section
/// or a malformed line is a usage error. Records in `from_file` the options set from the file.
/// Must be called before the options it may set are added (CLI11 runs option callbacks in the
/// order of definition, and this one must come first).
CLI::Option* add_pipeline_config(CLI::App* app, std::set<std::string>& from_file);

/// The long names ("--knee") of the options of `app` given on the command line (not counting
/// those in `from_file`).
std::set<std::string> given_options(const CLI::App* app, const std::set<std::string>& from_file);

}  // namespace gaitkin::cli
