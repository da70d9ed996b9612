// foa_mutation: mutation tests of the `foa` binary (docs/reliability.md).
// Each case takes one of the shipped scenarios or instances, replaces one
// to three of its numbers with an extreme value (a flipped sign, 0, ±1e±300,
// NaN, inf, a count far past its limit), and runs the real `foa` on it with
// a time limit. The contract of docs/cli.md must hold for every case:
//
//  * exit 0 with nothing on stderr, the --out files written; or
//  * exit 2 with exactly one line on stderr, nothing on stdout, no --out;
//  * never exit 1 (a bug), a signal, or a run past the time limit (a hang).
//
//   foa_mutation --foa build/bin/foa --root . --runs 300 --seed 1 --jobs 2
//   foa_mutation --foa build/bin/foa --root . --seed 1 --only 137   # one case again
//
// Case i of seed S is the same mutation on every machine (its generator is
// seeded by S and i alone), so a failure is replayed with --only i. A
// failing case prints the command, the changed lines and foa's stderr; with
// --keep DIR its mutated file is kept there too. The last lines count the
// runs that exited 0 and 2, then "N passed, N failed"; the exit status is 1
// if any case failed.
//
// Warnings:
//  1. The demo runs 3 steps (the dense one 1) and the experiments 20
//     (--steps), so the file's `steps` only matters when it is refused: the
//     cases test reading and running, not endurance (scripts/soak.sh does).
//  2. Values that are large but within the documented limits (say 10^6
//     particles a target) make legitimately long runs; the values below are
//     either past the limits or cheap, so the time limit only catches hangs.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void WriteAll(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A number token of a file: [begin, end) of its text.
struct Token {
  std::size_t begin = 0;
  std::size_t end = 0;
};

bool IsWordChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.';
}

// The numbers of `text` outside strings and (YAML) comments, and not part
// of a name such as "2-local".
std::vector<Token> NumberTokens(const std::string& text, bool yaml) {
  std::vector<Token> tokens;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"' && (i == 0 || text[i - 1] != '\\')) in_string = !in_string;
    if (in_string) continue;
    if (yaml && c == '#') {
      i = text.find('\n', i);
      if (i == std::string::npos) break;
      continue;
    }
    const bool starts = std::isdigit(static_cast<unsigned char>(c)) != 0 ||
                        (c == '-' && i + 1 < text.size() &&
                         std::isdigit(static_cast<unsigned char>(text[i + 1])) != 0);
    if (!starts || (i > 0 && (IsWordChar(text[i - 1]) || text[i - 1] == '-'))) continue;
    std::size_t end = i + 1;
    while (end < text.size() &&
           (IsWordChar(text[end]) || ((text[end] == '-' || text[end] == '+') &&
                                      (text[end - 1] == 'e' || text[end - 1] == 'E')))) {
      ++end;
    }
    if (end < text.size() && text[end] == '-') {  // "2-local"
      i = end;
      continue;
    }
    tokens.push_back({i, end});
    i = end - 1;
  }
  return tokens;
}

// What a number may become. The YAML spellings of NaN and infinity are
// .nan and .inf; in JSON they are errors, which must be one line too.
std::string Replacement(const std::string& old, bool yaml, std::mt19937_64& random) {
  static const std::vector<std::string> kCommon = {"0",
                                                   "-0",
                                                   "1",
                                                   "-1",
                                                   "0.5",
                                                   "1e300",
                                                   "-1e300",
                                                   "1e-300",
                                                   "-1e-300",
                                                   "1e308",
                                                   "1.7976931348623157e308",
                                                   "1e999",
                                                   "-1e999",
                                                   "1e9",
                                                   "-1e9",
                                                   "1e-9",
                                                   "1000001",
                                                   "10000001",
                                                   "100000001",
                                                   "2147483647",
                                                   "2147483648",
                                                   "-2147483649",
                                                   "4294967296",
                                                   "1e12",
                                                   "18446744073709551616",
                                                   "9223372036854775807",
                                                   "3.5"};
  static const std::vector<std::string> kYaml = {".nan", ".inf", "-.inf", "nan", "inf", "0x10"};
  static const std::vector<std::string> kJson = {"NaN", "Infinity", "-Infinity", "1e-400"};
  const std::vector<std::string>& special = yaml ? kYaml : kJson;
  const std::size_t choices = kCommon.size() + special.size() + 2;
  const std::size_t pick = std::uniform_int_distribution<std::size_t>(0, choices - 1)(random);
  if (pick < kCommon.size()) return kCommon[pick];
  if (pick < kCommon.size() + special.size()) return special[pick - kCommon.size()];
  if (pick == choices - 2) return old[0] == '-' ? old.substr(1) : "-" + old;  // the sign
  return old + "000000";                                                      // a million times
}

// One input file and how foa reads it; {} in `arguments` is the mutated
// file, {out} a path in the case's scratch folder that must not exist
// after exit 2.
struct Subject {
  std::string file;  // relative to --root
  std::vector<std::string> arguments;
};

std::vector<Subject> Subjects(const std::string& assignment) {
  return {
      {"scenarios/demo.yaml", {"demo", "--scenario", "{}", "--steps", "3", "--out", "{out}"}},
      {"scenarios/demo-dense.yaml", {"demo", "--scenario", "{}", "--steps", "1", "--out", "{out}"}},
      {"tests/data/scenarios/small.yaml",
       {"demo", "--scenario", "{}", "--steps", "3", "--out", "{out}", "--threads", "2"}},
      {"scenarios/line.yaml",
       {"experiment", "line", "--scenario", "{}", "--steps", "20", "--out", "{out}"}},
      {"scenarios/circle.yaml",
       {"experiment", "circle", "--scenario", "{}", "--steps", "20", "--out", "{out}"}},
      {"scenarios/solve_example.json", {"solve", "{}", "--out", "{out}"}},
      {"scenarios/solve_example.json",
       {"solve", "{}", "--assigner", "lagrangian", "--objective", "min-error", "--out", "{out}"}},
      {"tests/data/scene_small.json", {"solve", "{}", "--assigner", "greedy", "--out", "{out}"}},
      {"tests/data/explicit_small.json",
       {"solve", "{}", "--assigner", "exact", "--time-limit", "5", "--out", "{out}"}},
      {"tests/data/explicit_small.json", {"solve", "{}", "--bound", "--out", "{out}"}},
      {assignment,
       {"solve", "scenarios/solve_example.json", "--initial", "{}", "--switch-cost", "0.5", "--out",
        "{out}"}},
      {"tests/data/campaign_small.yaml", {"campaign", "{}", "--out", "{out}"}},
  };
}

struct Case {
  int index = 0;
  std::string command;  // for the report
  std::string changes;  // "line L: 'old' -> 'new'", one a line
  fs::path input;       // the mutated file
  fs::path scratch;     // the case's folder
  fs::path out;         // what --out names
  pid_t pid = 0;
  std::chrono::steady_clock::time_point started;
};

struct Options {
  std::string foa;
  fs::path root = ".";
  int runs = 300;
  std::uint64_t seed = 1;
  int jobs = 2;
  double time_limit_seconds = 30;
  int only = -1;
  fs::path keep;
};

int LineOf(const std::string& text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

// Writes case `index`'s mutated input into `scratch` and starts foa on it.
Case Start(const Options& options, const std::vector<Subject>& subjects, int index,
           const fs::path& scratch_root) {
  std::seed_seq seeds{options.seed, static_cast<std::uint64_t>(index)};
  std::mt19937_64 random(seeds);
  const Subject& subject = subjects[index % subjects.size()];
  const fs::path original =
      subject.file.front() == '/' ? fs::path(subject.file) : options.root / subject.file;
  std::string text = ReadAll(original);
  const bool yaml = original.extension() == ".yaml";
  const std::vector<Token> tokens = NumberTokens(text, yaml);

  Case run;
  run.index = index;
  run.scratch = scratch_root / ("case" + std::to_string(index));
  fs::create_directories(run.scratch);
  run.input = run.scratch / original.filename();
  run.out = run.scratch / (subject.arguments.front() == "solve" ? "out.json" : "out");
  // One to three distinct numbers, replaced from the last so that earlier
  // offsets stay valid.
  const int count = std::uniform_int_distribution<int>(1, 3)(random);
  std::vector<std::size_t> chosen;
  for (int i = 0; i < count && !tokens.empty(); ++i) {
    chosen.push_back(std::uniform_int_distribution<std::size_t>(0, tokens.size() - 1)(random));
  }
  std::sort(chosen.begin(), chosen.end());
  chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  std::string changes;
  for (auto it = chosen.rbegin(); it != chosen.rend(); ++it) {
    const Token& token = tokens[*it];
    const std::string old = text.substr(token.begin, token.end - token.begin);
    const std::string replacement = Replacement(old, yaml, random);
    changes = "  line " + std::to_string(LineOf(text, token.begin)) + ": '" + old + "' -> '" +
              replacement + "'\n" + changes;
    text.replace(token.begin, token.end - token.begin, replacement);
  }
  run.changes = changes;
  WriteAll(run.input, text);

  // The library's warnings (a filter's singular update) are for the
  // default --log-level; the contract of exit 0 is an empty stderr.
  std::vector<std::string> words = {options.foa, "--log-level", "error"};
  for (const std::string& argument : subject.arguments) {
    if (argument == "{}") {
      words.push_back(run.input.string());
    } else if (argument == "{out}") {
      words.push_back(run.out.string());
    } else if (argument.starts_with("scenarios/")) {
      words.push_back((options.root / argument).string());
    } else {
      words.push_back(argument);
    }
  }
  run.command = "foa";
  for (std::size_t i = 1; i < words.size(); ++i) run.command += " " + words[i];

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string out = (run.scratch / ".stdout").string();
  const std::string err = (run.scratch / ".stderr").string();
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  run.started = std::chrono::steady_clock::now();
  if (posix_spawn(&run.pid, options.foa.c_str(), &actions, nullptr, argv.data(), environ) != 0) {
    run.pid = 0;
  }
  posix_spawn_file_actions_destroy(&actions);
  return run;
}

// The state and CPU seconds of a running process, from /proc/PID/stat: a
// run past the time limit that spun ("R, 29 s of CPU") or one that waited
// or was starved of the processor ("S, 0.1 s of CPU").
std::string ProcessState(pid_t pid) {
  const std::string stat = ReadAll("/proc/" + std::to_string(pid) + "/stat");
  const std::size_t name_end = stat.rfind(')');
  if (name_end == std::string::npos) return "state unknown";
  std::istringstream fields(stat.substr(name_end + 2));
  std::vector<std::string> field((std::istream_iterator<std::string>(fields)),
                                 std::istream_iterator<std::string>());
  if (field.size() < 13) return "state unknown";
  // Fields 3, 14 and 15 of proc(5): state, user and system clock ticks.
  const double ticks = std::stod(field[11]) + std::stod(field[12]);
  std::ostringstream text;
  text << field[0] << ", " << ticks / static_cast<double>(sysconf(_SC_CLK_TCK)) << " s of CPU";
  return text.str();
}

// What is wrong with a finished case, or "" when it kept the contract.
std::string Verdict(const Case& run, int status, const std::string& hung_state) {
  if (run.pid == 0) return "could not start foa";
  if (!hung_state.empty()) return "no exit within the time limit (a hang): " + hung_state;
  if (!WIFEXITED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  const int code = WEXITSTATUS(status);
  const std::string out = ReadAll(run.scratch / ".stdout");
  const std::string err = ReadAll(run.scratch / ".stderr");
  if (code == 0) {
    if (!err.empty()) return "exit 0 with stderr: " + err;
    if (!fs::exists(run.out)) return "exit 0 without its --out";
    return "";
  }
  if (code == 2) {
    if (err.empty() || err.back() != '\n' || std::count(err.begin(), err.end(), '\n') != 1) {
      return "exit 2 without exactly one line on stderr: " + err;
    }
    if (!out.empty()) return "exit 2 with stdout: " + out;
    if (fs::exists(run.out)) return "exit 2, yet its --out exists";
    return "";
  }
  return "exit " + std::to_string(code) + ": " + err;
}

Options ParseOptions(int argc, char** argv) {
  Options options;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const std::string value = argv[i + 1];
    if (flag == "--foa") {
      options.foa = value;
    } else if (flag == "--root") {
      options.root = value;
    } else if (flag == "--runs") {
      options.runs = std::stoi(value);
    } else if (flag == "--seed") {
      options.seed = std::stoull(value);
    } else if (flag == "--jobs") {
      options.jobs = std::max(1, std::stoi(value));
    } else if (flag == "--time-limit") {
      options.time_limit_seconds = std::stod(value);
    } else if (flag == "--only") {
      options.only = std::stoi(value);
    } else if (flag == "--keep") {
      options.keep = value;
    } else {
      throw std::invalid_argument("unknown option " + flag);
    }
  }
  if (options.foa.empty()) throw std::invalid_argument("--foa is required");
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    options = ParseOptions(argc, argv);
  } catch (const std::exception& error) {
    std::cerr << "foa_mutation: " << error.what() << "\n";
    return 2;
  }
  std::string pattern = (fs::temp_directory_path() / "foa_mutation_XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    std::cerr << "foa_mutation: cannot create a scratch folder\n";
    return 2;
  }
  const fs::path scratch_root = pattern;

  // The warm start to mutate: foa's own answer for the example scene.
  const fs::path assignment = scratch_root / "solve_example_answer.json";
  const std::string answer_command = options.foa + " solve " +
                                     (options.root / "scenarios/solve_example.json").string() +
                                     " --out " + assignment.string();
  if (std::system(answer_command.c_str()) != 0) {
    std::cerr << "foa_mutation: cannot solve the example: " << answer_command << "\n";
    return 2;
  }
  const std::vector<Subject> subjects = Subjects(assignment.string());

  std::vector<int> indices;
  if (options.only >= 0) {
    indices.push_back(options.only);
  } else {
    for (int i = 0; i < options.runs; ++i) indices.push_back(i);
  }
  const auto limit = std::chrono::duration<double>(options.time_limit_seconds);
  int passed = 0;
  int failed = 0;
  int refused = 0;  // passed with exit 2
  std::vector<Case> running;
  std::size_t next = 0;
  while (next < indices.size() || !running.empty()) {
    while (next < indices.size() && static_cast<int>(running.size()) < options.jobs) {
      running.push_back(Start(options, subjects, indices[next++], scratch_root));
    }
    bool any_done = false;
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      std::string hung_state;
      bool done = it->pid == 0 || waitpid(it->pid, &status, WNOHANG) == it->pid;
      if (!done && std::chrono::steady_clock::now() - it->started > limit) {
        hung_state = ProcessState(it->pid);
        kill(it->pid, SIGKILL);
        waitpid(it->pid, &status, 0);
        done = true;
      }
      if (!done) {
        ++it;
        continue;
      }
      any_done = true;
      const std::string verdict = Verdict(*it, status, hung_state);
      if (verdict.empty()) {
        ++passed;
        if (WEXITSTATUS(status) == 2) ++refused;
      } else {
        ++failed;
        std::cout << "case " << it->index << " FAILED: " << verdict << "\n  " << it->command << "\n"
                  << it->changes;
        if (!options.keep.empty()) {
          fs::create_directories(options.keep);
          fs::copy_file(it->input,
                        options.keep / ("case" + std::to_string(it->index) + "_" +
                                        it->input.filename().string()),
                        fs::copy_options::overwrite_existing);
        }
      }
      if (options.only >= 0) {
        std::cout << "case " << it->index << ": " << it->command << "\n" << it->changes;
      }
      fs::remove_all(it->scratch);
      it = running.erase(it);
    }
    if (!any_done) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  fs::remove_all(scratch_root);
  std::cout << passed - refused << " ran (exit 0), " << refused << " refused (exit 2)\n"
            << passed << " passed, " << failed << " failed\n";
  return failed == 0 ? 0 : 1;
}
