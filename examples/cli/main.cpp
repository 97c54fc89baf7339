// The gaitkin command: `gaitkin <subcommand> [args]`, parsed by CLI11. Each subcommand lives in
// its own file (cmd_<name>.cpp) and adds itself with its options (the shared ones come from
// cli.hpp). Errors print one line on stderr: exit 2 for a usage error (whatever CLI11's own
// exit code), 1 for anything else; --help and --version print on stdout and exit 0.
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "gaitkin/version.hpp"

namespace {

using gaitkin::cli::Command;

// "gaitkin angles" for the subcommand CLI11 was in, else "gaitkin".
std::string where(const CLI::App& app) {
  const auto subs = app.get_subcommands();
  return subs.empty() ? std::string("gaitkin") : "gaitkin " + subs.front()->get_name();
}

Command add_version(CLI::App& app) {
  CLI::App* sub =
      gaitkin::cli::add_command(app, "version", "print gaitkin's version", "gaitkin version",
                                "Prints gaitkin's version, as gaitkin --version.\n");
  return {sub, [] {
            std::printf("gaitkin %s\n", gaitkin::version_string());
            return 0;
          }};
}

int usage_error(const CLI::App& app, const std::string& what, bool top_level = false) {
  const std::string w = top_level ? std::string("gaitkin") : where(app);
  std::fprintf(stderr, "%s: %s (see %s --help)\n", w.c_str(), what.c_str(), w.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gaitkin::cli;
  set_command_arguments(argc, argv);

  CLI::App app;
  setup_main_app(app);
  // Only the subcommand named by argv[1] is defined (every one when argv[1] names none: for
  // gaitkin --help, a misplaced option or an unknown command): defining all of them costs more
  // than the rest of a short subcommand's start-up (docs/performance.md).
  using Add = Command (*)(CLI::App&);
  static const std::pair<const char*, Add> kCommands[] = {
      {"agree", add_agree},     {"angles", add_angles}, {"batch", add_batch},
      {"convert", add_convert}, {"cycles", add_cycles}, {"events", add_events},
      {"filter", add_filter},   {"info", add_info},     {"kinect", add_kinect},
      {"norms", add_norms},     {"plates", add_plates}, {"report", add_report},
      {"version", add_version}};
  const std::string first = argc > 1 ? argv[1] : "";
  bool named = false;
  for (const auto& [name, add] : kCommands) named = named || first == name;
  std::vector<Command> commands;
  for (const auto& [name, add] : kCommands)
    if (!named || first == name) commands.push_back(add(app));
  if (argc < 2) {
    std::cout << app.help();
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    if (app.get_subcommands().empty() && argv[1][0] != '-')
      return usage_error(app, std::string("unknown command '") + argv[1] + "'");
    if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
      // CLI11 lists them last to first, and names the app they were left over in.
      const CLI::App* in = e.get_name() == app.get_name() ? &app : app.get_subcommands().front();
      std::string extras;
      for (const std::string& s : in->remaining()) extras += (extras.empty() ? "" : " ") + s;
      return usage_error(app,
                         "unknown or misplaced argument(s) '" + extras + "'" +
                             (in == &app ? " before the command" : ""),
                         in == &app);
    }
    return usage_error(app, e.what());
  } catch (const UsageError& e) {
    return usage_error(app, e.what());
  }
  for (const Command& c : commands) {
    if (!app.got_subcommand(c.app)) continue;
    const std::string name = "gaitkin " + c.app->get_name();
    try {
      return c.run();
    } catch (const UsageError& e) {
      return usage_error(app, e.what());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
      return 1;
    }
  }
  return usage_error(app, "expected a command");
}
