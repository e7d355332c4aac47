// Every numeric option of every command refuses non-finite numbers (inf, an
// overflowing 1e309, their negatives, NaN) with exit code 2, a message naming
// the option, no crash and nothing written; and every numeric option states
// its accepted range in --help. The options are read from the commands'
// --help, so an option added later is checked without editing this test.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/run_command.hpp"
#include "support/temp_files.hpp"

namespace {

using eigenhand::test::CommandRun;
using eigenhand::test::run;
using eigenhand::test::run_in;

struct NumericOption {
  std::string command;  // "simulate", "bench analyze", ...
  std::string name;     // its long name, or its only name ("-k")
  std::string type;     // CLI11's type text, e.g. "FLOAT:[-10, 10] m x 3"
  int values = 1;       // how many numbers it takes
};

// The names listed under "Subcommands:" in a --help text.
std::vector<std::string> subcommands(const std::string& help) {
  std::vector<std::string> out;
  std::istringstream in(help);
  std::string line;
  bool in_list = false;
  const std::regex entry(R"(^  ([a-z][a-z0-9-]*)\s)");
  while (std::getline(in, line)) {
    if (line.rfind("Subcommands:", 0) == 0) {
      in_list = true;
      continue;
    }
    if (line.empty()) in_list = false;  // the list ends at a blank line (a footer may follow)
    std::smatch m;
    if (in_list && std::regex_search(line, m, entry)) out.push_back(m[1]);
  }
  return out;
}

// The options of a --help text whose type is a number.
std::vector<NumericOption> numeric_options(const std::string& command, const std::string& help) {
  std::vector<NumericOption> out;
  std::istringstream in(help);
  std::string line;
  // "  -n,--count INT:[1, 100000]=400   text": names, then the type up to two spaces or the end.
  const std::regex option(R"(^  (-[^ ]+) ((?:FLOAT|INT|UINT|NUMBER)(?:[^ ]| (?! ))*))");
  const std::regex count(R"( x ([0-9]+))");
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, option)) continue;
    NumericOption o{command, "", m[2], 1};
    std::stringstream names(m[1].str());
    for (std::string n; std::getline(names, n, ',');)
      if (o.name.empty() || n.rfind("--", 0) == 0) o.name = n;
    std::smatch c;
    if (std::regex_search(o.type, c, count)) o.values = std::stoi(c[1]);
    out.push_back(o);
  }
  return out;
}

// Every numeric option of every command and subcommand.
std::vector<NumericOption> read_numeric_options() {
  std::vector<NumericOption> out;
  std::vector<std::string> todo = subcommands(run("--help").output);
  for (std::size_t i = 0; i < todo.size(); ++i) {
    const std::string help = run(todo[i] + " --help").output;
    for (const std::string& sub : subcommands(help)) todo.push_back(todo[i] + " " + sub);
    for (const NumericOption& o : numeric_options(todo[i], help)) out.push_back(o);
  }
  return out;
}

// The same, read once per test program.
const std::vector<NumericOption>& numeric_options_of_every_command() {
  static const std::vector<NumericOption> options = read_numeric_options();
  return options;
}

TEST(NumericOptions, HelpListsTheNumericOptionsOfEveryCommand) {
  const std::vector<NumericOption> options = numeric_options_of_every_command();
  // A floor that fails if the --help parsing above stops finding options.
  EXPECT_GT(options.size(), 100u);
  auto has = [&](const std::string& command, const std::string& name, int values) {
    for (const NumericOption& o : options)
      if (o.command == command && o.name == name) return o.values == values;
    return false;
  };
  EXPECT_TRUE(has("simulate", "--position", 3));
  EXPECT_TRUE(has("simulate", "--rpy", 3));
  EXPECT_TRUE(has("validate", "--position", 3));
  EXPECT_TRUE(has("contact", "--load", 1));
  EXPECT_TRUE(has("analyze", "--tendon-force", 1));
  EXPECT_TRUE(has("eigengrasps fit", "-k", 1));
  EXPECT_TRUE(has("bench analyze", "--seconds", 1));
}

TEST(NumericOptions, EveryNumericOptionStatesItsRange) {
  // A range validator adds ":RANGE" to the type ("FLOAT:[0, 10]", "INT:INT in [1 - 1024]").
  for (const NumericOption& o : numeric_options_of_every_command())
    EXPECT_NE(o.type.find(':'), std::string::npos) << o.command << " " << o.name << " " << o.type << ": no range";
}

TEST(NumericOptions, NonFiniteValuesExitTwoNamingTheOption) {
  const eigenhand::test::TempDir dir;
  struct Probe {
    NumericOption option;
    std::string value;
    CommandRun result;
  };
  std::vector<Probe> probes;
  const std::vector<std::string> bad = {"inf", "1e309", "-1e309", "nan"};
  // The sanitized binary starts ten times slower and the refusal comes
  // before any computation: there each option gets two of the four values,
  // in turn, so that every value still meets every kind of option.
  const std::size_t per_option = eigenhand::test::code_under_test_sanitized() ? 2 : bad.size();
  const std::vector<NumericOption>& options = numeric_options_of_every_command();
  for (std::size_t i = 0; i < options.size(); ++i)
    for (std::size_t k = 0; k < per_option; ++k) probes.push_back({options[i], bad[(i * per_option + k) % bad.size()], {}});
  // The runs wait mostly on the loader: four at a time.
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  for (int t = 0; t < 4; ++t)
    workers.emplace_back([&] {
      for (std::size_t i; (i = next++) < probes.size();) {
        Probe& p = probes[i];
        std::string args = p.option.command + " " + p.option.name + " " + p.value;
        for (int k = 1; k < p.option.values; ++k) args += " 0";
        p.result = run_in(dir.path().string(), args);
      }
    });
  for (std::thread& w : workers) w.join();
  for (const Probe& p : probes) {
    const std::string what = p.option.command + " " + p.option.name + " " + p.value;
    const CommandRun& r = p.result;
    EXPECT_EQ(r.code, 2) << what << "\n" << r.output;
    EXPECT_NE(r.output.find(p.option.name), std::string::npos) << what << "\n" << r.output;
    const bool says_why = r.output.find("finite") != std::string::npos || r.output.find("not in range") != std::string::npos ||
                          r.output.find("NaN is not a number") != std::string::npos;
    EXPECT_TRUE(says_why) << what << "\n" << r.output;
  }
  EXPECT_GT(probes.size(), 100 * per_option);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << "a refused command wrote a file";
}

TEST(NumericOptions, RangesAreStatedAndEnforced) {
  // Finite values outside a physical range are refused with the range in the message.
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"simulate --position 1e300 0 0", "--position: must be a finite number in [-10, 10] m, got '1e300'"},
      {"simulate --rpy 0 0 11", "--rpy: must be a finite number in [-10, 10] rad, got '11'"},
      {"simulate --friction 1e6", "--friction: must be a finite number in [0, 10], got '1e6'"},
      {"analyze --tendon-force 1e300", "--tendon-force: must be a finite number in [0, 10000] N, got '1e300'"},
      {"contact --model winkler --load 1e308 --friction 0.8 --finger-radii 0.01 inf --object-radii 0.02 0.02 "
       "--depth 0.002 --modulus 1e6",
       "--load: must be a finite number in (0, 10000] N, got '1e308'"},
      {"contact --model hertz --load 0.1 --friction 0.8 --finger-radii 0.01 inf --object-radii 0.02 0.02 "
       "--finger-modulus 2e6 --finger-poisson -1 --object-modulus inf --object-poisson 0.3",
       "--finger-poisson: must be a finite number in (-1, 0.5], got '-1'"},
      {"validate --timestep 0", "--timestep: must be a finite number in (0, 0.1] s, got '0'"},
  };
  for (const Case& c : cases) {
    const CommandRun r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
  }
}

}  // namespace
