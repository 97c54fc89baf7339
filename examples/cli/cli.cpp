// The gaitkin command's option vocabulary on CLI11 (cli.hpp).
#include "cli.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>
#include <utility>

#include "gaitkin/lab_axes.hpp"
#include "gaitkin/version.hpp"

namespace gaitkin::cli {
namespace {

// The synopsis and the explanation of each app's --help, set by add_command().
std::map<const CLI::App*, std::pair<std::string, std::string>>& help_texts() {
  static std::map<const CLI::App*, std::pair<std::string, std::string>> texts;
  return texts;
}

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : separator) + s;
  return out;
}

bool parse_double(const std::string& s, double& v) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return false;
  // decimal only: strtod would read "0x10" as 16
  if (s.find_first_of("xXpP") != std::string::npos) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && errno == 0;
}

}  // namespace

HelpFormatter::HelpFormatter() {
  column_width(34);
  label("REQUIRED", "(required)");
}

std::string HelpFormatter::make_help(const CLI::App* app, std::string name,
                                     CLI::AppFormatMode mode) const {
  if (mode == CLI::AppFormatMode::Sub) return make_expanded(app);
  const auto& texts = help_texts();
  const auto it = texts.find(app);
  std::ostringstream out;
  if (app->get_parent() == nullptr) {
    out << "gaitkin " << version_string() << ": " << app->get_description() << "\n\n";
    out << "usage: gaitkin <command> [arguments]   (gaitkin <command> --help for details)\n";
  } else if (it != texts.end()) {
    out << "usage: " << it->second.first << "\n\n" << it->second.second << "\n";
  } else {
    out << make_usage(app, std::move(name));
  }
  const std::string positionals = make_positionals(app);
  if (!positionals.empty()) out << positionals;
  out << make_groups(app, mode) << make_subcommands(app, mode);
  const std::string footer = make_footer(app);
  if (!footer.empty()) out << "\n" << footer;
  return out.str();
}

void setup_main_app(CLI::App& app) {
  app.name("gaitkin");
  app.description("lower-body gait kinematics from marker trajectories");
  app.formatter(std::make_shared<HelpFormatter>());
  app.set_help_flag("-h,--help", "print this help and exit");
  app.set_version_flag("--version", std::string("gaitkin ") + version_string(),
                       "print gaitkin's version and exit (as gaitkin version)");
  app.require_subcommand(1);
}

CLI::App* add_command(CLI::App& parent, const std::string& name, const std::string& summary,
                      const std::string& synopsis, const std::string& text) {
  CLI::App* sub = parent.add_subcommand(name, summary);
  sub->group("commands");
  sub->set_help_flag("-h,--help", "print this help and exit");
  help_texts()[sub] = {synopsis, text};
  return sub;
}

// ---- validators ------------------------------------------------------------------------

CLI::Validator one_of(std::vector<std::string> choices) {
  return CLI::Validator(
      [choices](std::string& v) {
        for (const std::string& c : choices)
          if (v == c) return std::string();
        return "expected one of " + join(choices, ", ") + ", got '" + v + "'";
      },
      "");
}

CLI::Validator whole_number(long lo, long hi) {
  return CLI::Validator(
      [lo, hi](std::string& v) {
        char* end = nullptr;
        errno = 0;
        const long long n = v.empty() ? 0 : std::strtoll(v.c_str(), &end, 10);
        if (!v.empty() && !std::isspace(static_cast<unsigned char>(v[0])) && *end == '\0' &&
            errno == 0 && n >= lo && n <= hi)
          return std::string();
        return "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
               ", got '" + v + "'";
      },
      "");
}

CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& v) {
        double x = 0;
        if (parse_double(v, x) && std::isfinite(x) && x > 0) return std::string();
        return "expected a number greater than 0, got '" + v + "'";
      },
      "");
}

CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& v) {
        double x = 0;
        if (parse_double(v, x) && std::isfinite(x)) return std::string();
        return "expected a finite number, got '" + v + "'";
      },
      "");
}

CLI::Validator existing_file() {
  return CLI::Validator(
      [](std::string& v) {
        std::error_code ec;
        const auto s = std::filesystem::status(v, ec);
        if (std::filesystem::is_directory(s)) return "expected a file, got the folder '" + v + "'";
        if (!std::filesystem::exists(s)) return "expected an existing file, got '" + v + "'";
        return std::string();
      },
      "");
}

CLI::Validator existing_folder() {
  return CLI::Validator(
      [](std::string& v) {
        std::error_code ec;
        if (std::filesystem::is_directory(v, ec)) return std::string();
        return "expected an existing folder, got '" + v + "'";
      },
      "");
}

CLI::Validator output_path(std::vector<std::string> extensions, bool dash) {
  return CLI::Validator(
      [extensions, dash](std::string& v) {
        if (v == "-") {
          if (dash) return std::string();
          return std::string(
              "expected a file name, got '-' (standard output is not possible here)");
        }
        if (!extensions.empty()) {
          const auto dot = v.rfind('.');
          std::string ext = dot == std::string::npos ? std::string() : v.substr(dot + 1);
          for (char& c : ext)
            if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
          bool ok = false;
          for (const std::string& e : extensions) ok = ok || e == ext;
          if (!ok) {
            std::string list;
            for (std::size_t i = 0; i < extensions.size(); ++i)
              list += (i == 0                                ? "."
                       : i + 1 == extensions.size() && !dash ? " or ."
                                                             : ", .") +
                      extensions[i];
            return "expected a " + list + " file" + (dash ? " or '-'" : "") + ", got '" + v + "'";
          }
        }
        std::error_code ec;
        if (std::filesystem::is_directory(v, ec))
          return "expected a file name, got the folder '" + v + "'";
        std::string folder = std::filesystem::path(v).parent_path().string();
        if (folder.empty()) folder = ".";
        if (!std::filesystem::is_directory(folder, ec))
          return "the folder '" + folder + "' of '" + v + "' does not exist";
        if (::access(folder.c_str(), W_OK) != 0)
          return "cannot write in the folder '" + folder + "' of '" + v + "'";
        return std::string();
      },
      "");
}

// ---- shared options ----------------------------------------------------------------------

CLI::Option* add_input(CLI::App* app, const std::string& name, std::string& into,
                       const std::string& help) {
  return app->add_option(name, into, help)->required()->check(existing_file())->type_name("FILE");
}

CLI::Option* add_out(CLI::App* app, std::string& into, const std::string& type,
                     const std::string& help, std::vector<std::string> extensions, bool dash) {
  return app->add_option("-o,--out", into, help)
      ->type_name(type)
      ->check(output_path(std::move(extensions), dash));
}

CLI::Option* add_subject(CLI::App* app, std::string& into) {
  return app
      ->add_option("--subject", into,
                   "the subject's measurements: a Vicon .vsk, gaitkin JSON or a C3D's "
                   "PROCESSING group;\ndefault: TRIAL's PROCESSING group")
      ->type_name("S.vsk|json|c3d")
      ->check(existing_file());
}

CLI::Option* add_static(CLI::App* app, std::string& into, const std::string& help) {
  return app->add_option("--static", into, help)->type_name("STATIC.c3d")->check(existing_file());
}

CLI::Option* add_prefix(CLI::App* app, std::string& into) {
  return app
      ->add_option("--prefix", into, "use that subject's markers (Vicon's 'Subject:LASI' labels)")
      ->type_name("SUBJECT:");
}

CLI::Option* add_up(CLI::App* app, std::string& into) {
  return app
      ->add_option("--up", into,
                   "the lab's vertical axis; default: the file's (C3D POINT:Y_SCREEN), else the\n"
                   "lab axis the pelvis points up along; checked against the pelvis and the force\n"
                   "plates, a contradiction is an error ([lab] in --config)")
      ->type_name("+X|-X|+Y|-Y|+Z|-Z")
      ->check(CLI::Validator(
          [](std::string& v) {
            return parse_lab_axis(v) ? std::string()
                                     : "expected one of +X -X +Y -Y +Z -Z, got '" + v + "'";
          },
          ""));
}

CLI::Option* add_threads(CLI::App* app, int& into) {
  return app
      ->add_option("--threads", into,
                   "solve chunks of 100 frames on N threads (default 1; results identical for "
                   "any N)")
      ->type_name("N")
      ->check(whole_number(1, 256));
}

CLI::Option* add_walking(CLI::App* app, std::string& into, const std::string& help) {
  return app->add_option("--walking", into, help)
      ->type_name("toward|away")
      ->check(one_of({"toward", "away"}));
}

void add_lowpass(CLI::App* app, double& cutoff_hz, int& order, bool cutoff_required,
                 const std::string& group) {
  CLI::Option* c =
      app->add_option("--cutoff", cutoff_hz,
                      "cut-off frequency of the zero-phase Butterworth filter (forward and\n"
                      "backward, as scipy's sosfiltfilt); below Nyquist")
          ->type_name("HZ")
          ->check(positive_number())
          ->group(group);
  if (cutoff_required) c->required();
  app->add_option("--order", order,
                  "design order (default 2: the usual gait '4th-order zero-lag' filter)")
      ->type_name("N")
      ->check(whole_number(1, 20))
      ->group(group);
}

CLI::Option* add_fill_gaps(CLI::App* app, long& into, const std::string& group) {
  return app
      ->add_option("--fill-gaps", into,
                   "first fill interior gaps of up to MAXFRAMES frames by a cubic spline\n"
                   "(gaps at the ends are never extrapolated)")
      ->type_name("MAXFRAMES")
      ->check(whole_number(1, 1000000))
      ->group(group);
}

CLI::Option* add_smooth(CLI::App* app, std::string& into, const std::string& help) {
  return app->add_option("--smooth", into, help)
      ->type_name("auto|WEIGHT")
      ->expected(0, 1)
      ->default_str("auto");
}

// ---- the pipeline file -------------------------------------------------------------------

const std::vector<PipelineKey>& pipeline_keys() {
  static const std::vector<PipelineKey> keys = {
      {"filter", "cutoff"}, {"filter", "order"}, {"gaps", "fill-gaps"},
      {"model", "method"},  {"model", "knee"},   {"model", "ankle"},
      {"model", "no-heel"}, {"model", "smooth"}, {"lab", "up"},
  };
  return keys;
}

namespace {

std::string sections_list() {
  std::vector<std::string> names;
  for (const PipelineKey& k : pipeline_keys())
    if (names.empty() || names.back() != std::string("[") + k.section + "]")
      names.push_back(std::string("[") + k.section + "]");
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return out;
}

void apply_pipeline_file(CLI::App& app, const std::string& path, std::set<std::string>& from_file) {
  std::vector<CLI::ConfigItem> items;
  try {
    items = CLI::ConfigINI().from_file(path);
  } catch (const CLI::FileError&) {
    throw CLI::FileError("--config: cannot read '" + path + "'");
  }
  const std::string where = "--config '" + path + "': ";
  // CLI11's reader skips lines shorter than three characters: refuse them instead, a file with
  // a line it does not understand is malformed.
  {
    std::ifstream in(path);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      const auto first = line.find_first_not_of(" \t\r");
      if (first == std::string::npos || line[first] == ';' || line[first] == '#') continue;
      const auto last = line.find_last_not_of(" \t\r");
      if (last - first + 1 < 3)
        throw CLI::ConfigError(where + "line " + std::to_string(n) + " '" +
                               line.substr(first, last - first + 1) +
                               "' is neither [section] nor key = value");
    }
  }
  std::set<std::string> seen;
  for (const CLI::ConfigItem& item : items) {
    if (item.name == "++" || item.name == "--") continue;  // CLI11's section markers
    if (item.parents.empty())
      throw CLI::ConfigError(where + "'" + item.name +
                             "' is outside a section; expected it under " + sections_list());
    const std::string section = join(item.parents, ".");
    const PipelineKey* key = nullptr;
    std::vector<std::string> allowed;
    bool known_section = false;
    for (const PipelineKey& k : pipeline_keys()) {
      if (section != k.section) continue;
      known_section = true;
      allowed.push_back(k.key);
      if (item.name == k.key) key = &k;
    }
    if (!known_section)
      throw CLI::ConfigError(where + "unknown section [" + section + "]; expected " +
                             sections_list());
    if (!key)
      throw CLI::ConfigError(where + "unknown key '" + item.name + "' in [" + section +
                             "]; expected " + join(allowed, ", "));
    const std::string option = std::string("--") + key->key;
    if (!seen.insert(option).second)
      throw CLI::ConfigError(where + "'" + item.name + "' is given twice in [" + section + "]");
    if (item.inputs.size() != 1)
      throw CLI::ConfigError(where + "'" + item.name + "' in [" + section +
                             "] takes one value, got " + std::to_string(item.inputs.size()));
    CLI::Option* op = app.get_option(option);
    if (!op->empty()) continue;  // the command line wins
    const std::string& value = item.inputs.front();
    if (op->get_expected_min() == 0 && op->get_expected_max() > 0) {  // an optional value
      if (value == "false") continue;                                 // as if not given
    } else if (op->get_expected_min() == 0) {                         // a flag: true or false
      if (value != "true" && value != "false")
        throw CLI::ConfigError(where + "'" + item.name + "' in [" + section +
                               "]: expected true or false, got '" + value + "'");
      if (value == "false") {
        from_file.insert(option);
        continue;
      }
    }
    op->add_result(value);
    from_file.insert(option);
  }
}

}  // namespace

CLI::Option* add_pipeline_config(CLI::App* app, std::set<std::string>& from_file) {
  return app
      ->add_option_function<std::string>(
          "--config",
          [app, &from_file](const std::string& path) {
            apply_pipeline_file(*app, path, from_file);
          },
          "pipeline settings from an INI file: [filter] cutoff, order; [gaps] fill-gaps;\n"
          "[model] method, knee, ankle, no-heel, smooth (docs/cli.md); the command line wins")
      ->type_name("pipeline.ini")
      ->check(existing_file())
      ->configurable(false);
}

std::set<std::string> given_options(const CLI::App* app, const std::set<std::string>& from_file) {
  std::set<std::string> given;
  for (const CLI::Option* op : app->get_options()) {
    if (op->count() == 0 || !op->nonpositional()) continue;
    const std::string name = op->get_name(false, false);
    if (!from_file.count(name)) given.insert(name);
  }
  return given;
}

}  // namespace gaitkin::cli
