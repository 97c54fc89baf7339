// The gaitkin command: `gaitkin <subcommand> [args]`, parsed by CLI11. Each subcommand lives in
// its own file (cmd_<name>.cpp) and adds itself with its options (the shared ones come from
// cli.hpp). Errors print one line on stderr: exit 2 for a usage error (whatever CLI11's own
// exit code), 1 for anything else; --help and --version print on stdout and exit 0.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "gaitkin/version.hpp"

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

// glibc 2.33 has mallinfo2(), which the heap's setup below reads.
#if defined(__linux__) && defined(__GLIBC__) && defined(MADV_HUGEPAGE)
#if __GLIBC_PREREQ(2, 33)
#define GAITKIN_HEAP_IN_HUGE_PAGES 1
#endif
#endif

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

// The heap in transparent huge pages (Linux with glibc, where the kernel gives them on
// madvise()): a trial's arrays are a few MB (Movement_trial.c3d: 3.4 MB of positions and
// analog samples) that a fresh process would otherwise fault in 4 KiB at a time, which was most
// of `gaitkin info`'s time (docs/performance.md, "Start-up"). Blocks up to glibc's largest mmap
// threshold (32 MB) come from the main heap, which grows 16 MB at a time and is not trimmed
// below 64 MB (for every arena: `batch`'s workers may keep that much freed memory each); the
// heap from the first 2 MB boundary above what growing it wrote is marked MADV_HUGEPAGE, and
// the address space below that boundary (about 2 MB at most, never touched beyond its first
// pages and the one at the header growing it wrote) is taken once, so the trial's arrays start
// above it. Where the kernel gives no huge page, this changes nothing; where the heap did not
// grow by brk (the block outside the new break), nothing is marked.
// Kept for the process's life (volatile: the store, so the malloc() before it, is not elided as
// a write nothing reads).
void* volatile heap_below_boundary = nullptr;
void heap_in_huge_pages() {
#ifdef GAITKIN_HEAP_IN_HUGE_PAGES
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  if (!mallopt(M_MMAP_THRESHOLD, 32 << 20) || !mallopt(M_TRIM_THRESHOLD, 64 << 20) ||
      !mallopt(M_TOP_PAD, 16 << 20))
    return;
  const auto old_break = reinterpret_cast<std::uintptr_t>(::sbrk(0));
  // A block just larger than the heap's free top (mallinfo2's keepcost) is taken from the top
  // and grows the heap by the pad; taking it writes the new top's header just past it, before
  // anything is marked, so the 2 MB range holding that header has a 4 KiB page and gets no huge
  // page: the marked range starts above it. Given back, the block is the top's start again
  // (volatile: the pair is not elided).
  const std::size_t size = mallinfo2().keepcost + (64u << 10);
  void* volatile grow = std::malloc(size);
  const auto here = reinterpret_cast<std::uintptr_t>(grow);
  const auto written = here + size + 64;
  std::free(grow);
  const auto new_break = reinterpret_cast<std::uintptr_t>(::sbrk(0));
  const std::uintptr_t lo = (written + huge - 1) & ~(huge - 1);
  const std::uintptr_t hi = new_break & ~(huge - 1);
  // The block must have come from the top of the brk heap it grew (a few hundred KB of the old
  // top may lie below the old break), with a whole huge page above the boundary; else nothing
  // is marked. Marked before the block below the boundary is taken from the top's start:
  // taking it writes the top's header just below the boundary.
  const bool grown = grow != nullptr && new_break >= old_break + (4u << 20) &&
                     here + (16u << 20) >= old_break && here < new_break && hi >= lo + huge;
  const bool marked = grown && ::madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE) == 0;
  if (marked) heap_below_boundary = std::malloc(lo - here - 32);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gaitkin::cli;
  heap_in_huge_pages();
  std::string line;
  for (int i = 0; i < argc; ++i) line += (i ? " " : "") + std::string(argv[i]);
  set_command_line(line);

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
