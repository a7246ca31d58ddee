// singc, the command-line compiler: a .sym file in, a solver binary (or its equations, or its
// C++ sources) out. Errors in the input exit with code 2, failed builds with code 1.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>

#include <singc/codegen.hpp>
#include <singc/frontend.hpp>
#include <singc/written_value.hpp>

namespace {

namespace fs = std::filesystem;

struct Options {
  std::string input;
  std::string output;
  std::string emit_cpp;
  bool emit_equations = false;
  bool no_cache = false;
  bool no_build = false;
  bool verbose = false;
  std::string frames = "composed";
  std::string legs = "reduced";
  std::string tip, root;
  std::vector<std::string> outputs;
  std::vector<std::string> fixes;
};

/// `--fix NAME=V`, V a number, for angles optionally with a `deg` suffix.
singc::Fix parse_fix(const std::string& arg) {
  const auto equals = arg.find('=');
  if (equals == std::string::npos || equals == 0)
    throw singc::FixError("--fix " + arg + ": expected NAME=VALUE");
  const std::string text = arg.substr(equals + 1);
  const singc::FixedValue fixed = singc::read_fixed_value(text);
  if (!fixed.value) throw singc::FixError("--fix " + arg + ": '" + text + "' is not a number");
  return {arg.substr(0, equals), *fixed.value, fixed.degrees};
}

std::vector<singc::Fix> parse_fixes(const std::vector<std::string>& args) {
  std::vector<singc::Fix> out;
  for (const auto& arg : args) out.push_back(parse_fix(arg));
  return out;
}

/// A combination of options that does not go together.
class OptionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

bool is_urdf(const std::string& path) {
  return path.size() > 5 && path.compare(path.size() - 5, 5, ".urdf") == 0;
}

/// The mechanism of a .sym file, or of a URDF file's chain to its --tip.
singc::ir::Mechanism read_mechanism(const Options& options) {
  const singc::LinkFrames frames =
      options.frames == "variables" ? singc::LinkFrames::variables : singc::LinkFrames::composed;
  const std::vector<singc::Fix> fixes = parse_fixes(options.fixes);
  if (is_urdf(options.input)) {
    if (options.tip.empty())
      throw OptionError(options.input +
                        ": a URDF file needs --tip LINK, the link whose twist is the output");
    return singc::compile_urdf(options.input, {options.tip, options.root, options.outputs}, fixes,
                               frames);
  }
  if (!options.tip.empty() || !options.root.empty() || !options.outputs.empty())
    throw OptionError("--tip, --root and --outputs choose a URDF file's chain, and " +
                      options.input + " is not a .urdf file");
  const singc::LegForm legs =
      options.legs == "full" ? singc::LegForm::full : singc::LegForm::reduced;
  return singc::compile_file(options.input, fixes, frames, legs);
}

int compile(const Options& options) {
  const singc::ir::Mechanism mechanism = read_mechanism(options);
  if (options.emit_equations) {
    std::cout << singc::print_equations(mechanism);
    return 0;
  }
  const auto sources = singc::emit_solver_sources(mechanism);
  std::optional<singc::TemporaryDirectory> scratch;
  fs::path source_dir;
  if (!options.emit_cpp.empty()) {
    source_dir = options.emit_cpp;
  } else {
    scratch.emplace();
    source_dir = scratch->path();
  }
  singc::write_sources(sources, source_dir);
  if (options.no_build) return 0;
  const fs::path output =
      options.output.empty() ? fs::path(mechanism.name + "_solver") : fs::path(options.output);
  if (options.verbose)
    std::cerr << "singc: building " << output.string() << " in " << source_dir.string() << "\n";
  const singc::BuildTools tools = singc::default_build_tools();
  const std::optional<fs::path> cached =
      options.no_cache ? std::nullopt
                       : singc::cache_entry(sources, tools, mechanism.name + "_solver");
  if (cached && singc::copy_from_cache(*cached, output)) {
    std::cerr << "singc: wrote " << output.string() << " (unchanged mechanism: from the cache "
              << cached->parent_path().string() << ")\n";
    return 0;
  }
  const auto result = singc::build_solver(source_dir, mechanism.name, output, tools);
  if (options.verbose || !result.ok) std::cerr << result.log;
  if (!result.ok) {
    std::cerr << "error: building the solver for '" << mechanism.name
              << "' failed (the output of cmake and the compiler is above)\n";
    return 1;
  }
  if (cached) singc::store_in_cache(output, *cached);
  std::cerr << "singc: wrote " << output.string() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{
      "singc: compiles a .sym mechanism into a native solver of its configuration space and "
      "singularity sets.\nRun the solver with --help to see what it computes.",
      "singc"};
  app.add_option("file", options.input,
                 "the mechanism: a .sym file, or a robot's .urdf file with --tip")
      ->required();
  app.add_option("--tip", options.tip,
                 "for a URDF file: the link at the chain's end, whose twist is the output");
  app.add_option(
         "--outputs", options.outputs,
         "for a URDF file: the components of the tip's twist that are the outputs, of "
         "wx, wy, wz, vx, vy, vz (default: all six), as many as the chain has joints (fewer: "
         "a redundant arm, cspace and workspace only), "
         "e.g. --outputs vx,vy for a planar 2R arm")
      ->delimiter(',');
  app.add_option("--root", options.root,
                 "for a URDF file: the link at the chain's start, the ground (default: the "
                 "tree's root)");
  app.add_option("-o,--output", options.output,
                 "the solver binary to write (default: NAME_solver, NAME from the mechanism line)");
  app.add_flag("--emit-equations", options.emit_equations,
               "print the variables, the velocity matrix and every system in quadratic form, "
               "then stop");
  app.add_option("--emit-cpp", options.emit_cpp,
                 "write the generated C++ sources (and their CMakeLists.txt) into this directory");
  app.add_flag("--no-build", options.no_build, "stop after writing the sources (with --emit-cpp)");
  app.add_flag("--no-cache", options.no_cache,
               "always build, even when the cache holds a solver built from the same sources "
               "(cache: SINGC_CACHE_DIR, else $XDG_CACHE_HOME/singc or ~/.cache/singc)");
  app.add_option("--fix", options.fixes,
                 "a slice: fix a coordinate or angle (radians, or with a deg suffix) and leave "
                 "it out of every system, e.g. --fix phi=30deg (repeatable; the solver's "
                 "--param NAME=V moves the slice)");
  app.add_option("--frames", options.frames,
                 "how a spatial linkage's links are placed: 'composed' from the joint variables "
                 "along its tree (default), or each link's rotation and origin as 'variables' "
                 "with equations of their own (docs/language.md)")
      ->check(CLI::IsMember({"composed", "variables"}));
  app.add_option("--legs", options.legs,
                 "how a parallel linkage's legs enter its systems: each S-P-S or U-P-S leg "
                 "'reduced' to the distance between its ends (default), or 'full', every joint "
                 "as written (docs/language.md)")
      ->check(CLI::IsMember({"reduced", "full"}));
  app.add_flag("-v,--verbose", options.verbose, "show what cmake and the compiler print");
  app.set_version_flag("--version", "singc 0.1.0");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << " (see singc --help)\n";
    return 2;
  }
  try {
    return compile(options);
  } catch (const singc::CompileError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const OptionError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const singc::FixError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
