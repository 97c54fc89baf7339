// Loads the gom module (gaitkin-gom.so, built from cmd_angles_gom.cpp) for `gaitkin angles
// --method gom|segment`: only that path needs Ceres and its twenty shared libraries, so the
// executable does not link them and every other subcommand starts without them
// (docs/architecture.md, docs/performance.md). The module is looked for next to the executable
// (the build tree), then in the install's library folder (GAITKIN_CLI_MODULE_DIR, relative to
// the executable's folder).
#include <dlfcn.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "angles_options.hpp"
#include "commands.hpp"
#include "gaitkin/error.hpp"

#ifndef GAITKIN_CLI_MODULE_DIR
#define GAITKIN_CLI_MODULE_DIR "../lib/gaitkin"
#endif

namespace gaitkin::cli {
namespace {

constexpr const char* kModuleName = "gaitkin-gom.so";

// The folder of the running executable (/proc/self/exe), empty if unknown.
std::filesystem::path executable_folder() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

}  // namespace

namespace {

// The loaded module, its ABI checked (loaded once; it stays loaded until exit: its threads
// and static objects may still be alive). `method` names what needs it, for the message.
void* gom_module(const std::string& method) {
  static void* handle = nullptr;
  if (handle) return handle;
  const std::filesystem::path folder = executable_folder();
  const std::vector<std::filesystem::path> candidates = {
      folder / kModuleName, (folder / GAITKIN_CLI_MODULE_DIR / kModuleName).lexically_normal()};
  std::string looked;
  void* h = nullptr;
  for (const std::filesystem::path& p : candidates) {
    looked += (looked.empty() ? "" : ", ") + p.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec)) continue;
    h = ::dlopen(p.c_str(), RTLD_LAZY | RTLD_LOCAL);
    if (!h) {
      const char* why = ::dlerror();
      throw IoError(p.string(), std::string("cannot load the gom module: ") +
                                    (why ? why : "unknown dlopen error"));
    }
    break;
  }
  if (!h)
    throw std::runtime_error("--method " + method + " needs the gom module " + kModuleName +
                             ", which is not installed (looked for " + looked + ")");
  const auto abi = reinterpret_cast<GomModuleAbi>(::dlsym(h, "gaitkin_cli_gom_abi"));
  if (!abi || gom_module_abi() != abi())
    throw std::runtime_error(std::string("the gom module ") + kModuleName +
                             " does not belong to this gaitkin (expected '" + gom_module_abi() +
                             "', got '" + (abi ? abi() : "no gaitkin_cli_gom_abi") + "')");
  handle = h;
  return handle;
}

// A symbol of the module, or an error naming it.
void* gom_symbol(const std::string& method, const char* name) {
  void* f = ::dlsym(gom_module(method), name);
  if (!f)
    throw std::runtime_error(std::string("the gom module ") + kModuleName + " has no " + name);
  return f;
}

}  // namespace

int run_angles_gom_module(const AnglesOptions& o, const Trial& trial) {
  const auto run = reinterpret_cast<GomModuleRun>(gom_symbol(o.method, "gaitkin_cli_gom_run"));
  std::string error;
  const std::string line = command_line();
  const int status = run(&o, &trial, &line, &error);
  if (status == 2) throw UsageError(error);
  if (status != 0) throw std::runtime_error(error);
  return 0;
}

void load_gom_module() { gom_symbol("gom", "gaitkin_cli_gom_pig"); }

GomPigAngles gom_pig_angles_module(const AnglesOptions& o, const Trial& trial) {
  const auto run = reinterpret_cast<GomModulePig>(gom_symbol("gom", "gaitkin_cli_gom_pig"));
  GomPigAngles out;
  std::string error;
  const int status = run(&o, &trial, &out, &error);
  if (status == 2) throw UsageError(error);
  if (status != 0) throw std::runtime_error(error);
  return out;
}

}  // namespace gaitkin::cli
