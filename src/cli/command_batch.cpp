// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// `prominent batch INPUT... -o DIRECTORY [--command "field --rings 3"] [--jobs N]`: one subcommand over a
// collection of meshes (folders, glob patterns, manifests, single files), an output tree, and a summary
// table (summary.csv, summary.json): per mesh the counts, the repairs, the estimates, the timings and the
// outcome. Each mesh runs in a process of its own (a crash is an error row, not the end of the batch),
// supervised by `prominent batch --job`, which always leaves a record; a mesh whose content, command and
// version are those of its record is not run again. The Dask entry point (python/prominent/batch.py) runs
// the same `--job` command lines on a cluster, then `--collate` writes the same summary.

#include "common.h"
#include "io/atomic_file.h"

#include <prominent/io/mesh_report.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <glob.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace prominent::cli {

namespace {

namespace batch {  // a named namespace: the CLI is compiled as unity sources

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

/// the output extension of each subcommand batch can run.
const std::map<std::string, std::string> output_extensions{
    {"info", ".json"},  {"curvature", ".ply"}, {"field", ".ply"},  {"enhance", ".ply"}, {"color", ".ply"},
    {"render", ".png"}, {"compare", ".png"},   {"curves", ".svg"}, {"sheet", ".png"},   {"plate", ".pdf"}};
const std::vector<std::string> mesh_extensions{".ply", ".off", ".obj", ".stl"};
/// the version in the records: a new version runs every mesh again.
constexpr const char* version = "prominent 0.1.0";
/// what the job's log line of an error starts with (main.cpp's format).
constexpr const char* error_prefix = "prominent: error: ";

struct Batch_options {
  std::vector<std::string> inputs;
  std::string output;
  std::string command = "field";
  std::string format;  ///< output extension replacing the command's, e.g. .obj for enhance
  int jobs = 1;
  int threads = 0;         ///< per mesh; 0: the cores shared out between the jobs
  std::string max_memory;  ///< for the meshes run at the same time, and for each: empty, "0" or a size
  bool is_forced = false, is_plan = false, is_collate = false, is_quiet = false;
  std::vector<std::string> job;  ///< MESH OUTPUT RECORD LOG: supervise one mesh (internal)
};

/// One mesh of the batch and where its output, record and log go.
struct Job {
  std::string mesh;      ///< the path as found
  std::string relative;  ///< below its folder, glob prefix or manifest folder
  std::string output, record, log;
  bool is_up_to_date = false;
};

/// writes `bytes` to `path` atomically (`io::Atomic_file`, as every output); throws naming the file.
void write_file_atomically(const std::string& path, const std::string& bytes) {
  io::Atomic_file file(path);
  file.write(bytes);
  file.commit();
}

/// returns the lower-case extension of `path` with its dot.
std::string lower_extension(const fs::path& path) {
  std::string extension = path.extension().string();
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

bool is_mesh_path(const fs::path& path) {
  const std::string extension = lower_extension(path);
  return std::find(mesh_extensions.begin(), mesh_extensions.end(), extension) != mesh_extensions.end();
}

/// returns the words of `text` (split at white space).
std::vector<std::string> words_of(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

/// returns the 64-bit FNV-1a hash of the bytes of `path` in hexadecimal, or "" if it cannot be read.
std::string content_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::uint64_t hash = 14695981039346656037ull;
  std::vector<char> buffer(1 << 20);
  while (in) {
    in.read(buffer.data(), std::streamsize(buffer.size()));
    const std::streamsize count = in.gcount();
    for (std::streamsize i = 0; i < count; ++i) {
      hash ^= std::uint8_t(buffer[std::size_t(i)]);
      hash *= 1099511628211ull;
    }
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

/// returns the JSON document in `path`, or null when it is missing or unreadable.
Json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return Json::parse(in);
  } catch (const std::exception&) {
    return nullptr;
  }
}

/// returns true if `path` lies in `directory` or is it.
bool is_inside(const fs::path& path, const fs::path& directory) {
  const fs::path p = fs::weakly_canonical(path), d = fs::weakly_canonical(directory);
  auto mismatch = std::mismatch(d.begin(), d.end(), p.begin(), p.end());
  return mismatch.first == d.end();
}

/// appends the meshes of `input` (a folder, a glob pattern, a manifest or one mesh) as (path, relative).
void collect(const std::string& input, const fs::path& output,
             std::vector<std::pair<std::string, std::string>>& found) {
  if (input.find_first_of("*?[") != std::string::npos) {
    glob_t matches{};
    const int status = ::glob(input.c_str(), 0, nullptr, &matches);
    std::vector<std::string> paths(matches.gl_pathv, matches.gl_pathv + (status == 0 ? matches.gl_pathc : 0));
    ::globfree(&matches);
    // relative to the folder before the first wildcard
    const std::string prefix = input.substr(0, input.find_first_of("*?["));
    const fs::path base = fs::path(prefix).has_filename() ? fs::path(prefix).parent_path() : fs::path(prefix);
    for (const std::string& path : paths)
      if (fs::is_regular_file(path) && !is_inside(path, output))
        found.emplace_back(path, fs::path(path).lexically_relative(base.empty() ? "." : base).string());
    if (paths.empty()) throw Usage_error(input + ": the pattern matches no file");
    return;
  }
  if (fs::is_directory(input)) {
    if (is_inside(input, output))
      throw Usage_error(input + ": the input folder lies in the output directory " + output.string());
    std::vector<std::pair<std::string, std::string>> here;
    for (auto it = fs::recursive_directory_iterator(input, fs::directory_options::skip_permission_denied);
         it != fs::recursive_directory_iterator(); ++it) {
      if (it->is_directory() && is_inside(it->path(), output)) {
        it.disable_recursion_pending();
        continue;
      }
      if (it->is_regular_file() && is_mesh_path(it->path()))
        here.emplace_back(it->path().string(), it->path().lexically_relative(input).string());
    }
    std::sort(here.begin(), here.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    found.insert(found.end(), here.begin(), here.end());
    return;
  }
  if (!fs::exists(input)) throw Usage_error(input + ": no such file or folder");
  if (is_mesh_path(input)) {
    found.emplace_back(input, fs::path(input).filename().string());
    return;
  }
  // a manifest: one mesh per line, relative to the manifest's folder; '#' starts a comment
  std::ifstream in(input);
  if (!in) throw Usage_error(input + ": cannot read the manifest");
  const fs::path base = fs::path(input).parent_path();
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, line.find('#'));
    const auto first = line.find_first_not_of(" \t\r"), last = line.find_last_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const fs::path entry = line.substr(first, last - first + 1);
    const fs::path path = entry.is_absolute() ? entry : base / entry;
    const fs::path relative = entry.is_absolute() ? entry.filename() : entry.lexically_normal();
    found.emplace_back(path.string(), relative.string());
  }
}

/// returns the output extension of `options`.
std::string output_extension(const Batch_options& options, const std::string& command) {
  if (!options.format.empty()) return options.format.front() == '.' ? options.format : "." + options.format;
  return output_extensions.at(command);
}

/// returns the subcommand name of `options.command`; throws `Usage_error` unless batch can run it with its
/// options (checked once here, so that a typo is one message rather than an error row per mesh).
std::string checked_command(const Batch_options& options) {
  const std::vector<std::string> words = words_of(options.command);
  if (words.empty() || !output_extensions.count(words.front())) {
    std::string names;
    for (const auto& [name, extension] : output_extensions) names += (names.empty() ? "" : ", ") + name;
    throw Usage_error("--command '" + options.command + "': expected one of " + names + " and its options");
  }
  for (const std::string& word : words)
    if (word == "-o" || word == "--output" || word.rfind("--output=", 0) == 0)
      throw Usage_error("--command '" + options.command + "': the outputs are named by batch; give no -o");
  if (words.front() != "info") {
    std::vector<std::string> check = words;
    check.insert(check.begin() + 1, {"mesh.ply", "-o", "output" + output_extension(options, words.front())});
    check_command_line(check);
  }
  return words.front();
}

/// returns the jobs of the batch, in the order of the inputs (folders sorted by path).
std::vector<Job> make_plan(const Batch_options& options, const std::string& command) {
  const fs::path output = options.output;
  std::vector<std::pair<std::string, std::string>> found;
  for (const std::string& input : options.inputs) collect(input, output, found);
  const std::string extension = output_extension(options, command);
  std::vector<Job> jobs;
  for (const auto& [mesh, relative] : found) {
    Job job;
    job.mesh = mesh;
    job.relative = relative;
    fs::path stem = fs::path(relative);
    stem.replace_extension();
    job.output = (output / stem).string() + "." + command + extension;
    job.record = (output / "records" / stem).string() + ".json";
    job.log = (output / "logs" / stem).string() + ".log";
    jobs.push_back(job);
  }
  return jobs;
}

/// marks the jobs whose record holds the same input content, command and version (and whose output is
/// there, unless the mesh failed).
void mark_up_to_date(std::vector<Job>& jobs, const std::string& command_text) {
  for (Job& job : jobs) {
    const Json record = read_json(job.record);
    if (!record.is_object()) continue;
    const std::string hash = content_hash(job.mesh);
    job.is_up_to_date = !hash.empty() && record.value("hash", "") == hash &&
                        record.value("command", "") == command_text &&
                        record.value("version", "") == version && record.value("mesh", "") == job.mesh &&
                        (record.value("outcome", "") != "ok" || fs::exists(job.output));
  }
}

/// returns the seconds per stage of the "timings: read 0.01 s, base normals 0.2 s, write 0.003 s" line of
/// `log` (stage names with underscores for spaces).
Json parse_timings(const std::string& log) {
  Json stages = Json::object();
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("timings: ", 0) != 0) continue;
    std::istringstream items(line.substr(9));
    for (std::string item; std::getline(items, item, ',');) {
      std::vector<std::string> words = words_of(item);
      if (words.size() < 3 || words.back() != "s") continue;
      double seconds = 0;
      try {
        seconds = std::stod(words[words.size() - 2]);
      } catch (const std::exception&) {
        continue;
      }
      std::string stage;
      for (std::size_t k = 0; k + 2 < words.size(); ++k) stage += (k ? "_" : "") + words[k];
      stages[stage] = seconds;
    }
  }
  return stages;
}

/// returns the text of the file `path` ("" if it cannot be read).
std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// returns the last error line (without its prefix) of `log`, or "".
std::string last_error(const std::string& log) {
  std::string message;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(error_prefix, 0) == 0) message = line.substr(std::strlen(error_prefix));
  return message;
}

/// returns the report's counts, repairs and estimates as a record's fields.
Json report_fields(const io::Mesh_report& report) {
  const io::Mesh_statistics& m = report.mesh;
  std::string repairs;
  for (const std::string& line : report.read.repairs) repairs += (repairs.empty() ? "" : "; ") + line;
  return Json{{"format", report.format},
              {"input_points", report.soup.points},
              {"input_polygons", report.soup.polygons},
              {"vertices", m.vertices},
              {"faces", m.faces},
              {"connected_components", m.connected_components},
              {"boundary_loops", m.boundary_loops},
              {"non_manifold_vertices", m.non_manifold_vertices},
              {"degenerate_faces", m.degenerate_faces},
              {"duplicate_faces", m.duplicate_faces},
              {"isolated_vertices", m.isolated_vertices},
              {"duplicate_points", m.duplicate_points},
              {"repaired", report.read.repaired},
              {"vertex_order_preserved", report.read.vertex_order_preserved},
              {"repairs", repairs},
              {"median_edge_length", m.median_edge_length},
              {"noise", m.noise},
              {"problems", report.problems.size()}};
}

/// returns the name of the memory figure of the command line `words` (common.cpp): the subcommand, and for
/// a sheet its kind.
std::string memory_figure_name(const std::vector<std::string>& words) {
  if (words.empty() || words.front() != "sheet") return words.empty() ? std::string() : words.front();
  for (std::size_t k = 1; k < words.size(); ++k) {
    if (words[k] == "--kind" && k + 1 < words.size()) return "sheet --kind " + words[k + 1];
    if (words[k].rfind("--kind=", 0) == 0) return "sheet --kind " + words[k].substr(7);
  }
  return "sheet";
}

/// returns what a job of `command` runs, for the messages.
std::string job_description(const std::string& command) {
  return command == "info" ? "`prominent info`" : "`prominent info`'s report and `prominent " + command + "`";
}

/// what `prominent info`'s report leaves in a job's heap after `malloc_trim`, per vertex: the peak of
/// `batch` with `--command field` over that of `field` alone, 1M and 4M vertices (benchmark/RESULTS.md).
constexpr double report_leftover_per_vertex = 75;

/// returns the estimated peak memory of one mesh's job: `prominent info`'s report, then the command, one
/// after the other in the same process (most of the report's memory is freed before the command reads
/// the mesh).
double job_memory(const std::string& command, std::size_t vertices) {
  if (command == "info") return estimate_memory("info", vertices);
  return std::max(estimate_memory("info", vertices),
                  estimate_memory(command, vertices, report_leftover_per_vertex));
}

/// returns the largest vertex count whose job fits in `bytes`.
std::size_t largest_fitting_job(const std::string& command, double bytes) {
  if (command == "info") return largest_fitting_mesh("info", bytes);
  return std::min(largest_fitting_mesh("info", bytes),
                  largest_fitting_mesh(command, bytes, report_leftover_per_vertex));
}

/// throws, naming `mesh`, if its job is estimated to need more than `limit` (before the mesh is read).
void check_job_memory(const std::string& mesh, const std::string& command, const Memory_limit& limit) {
  if (limit.bytes == 0) return;
  const std::size_t vertices = io::declared_vertex_count(mesh);
  const double needed = job_memory(command, vertices);
  if (needed <= double(limit.bytes)) return;
  throw std::runtime_error(
      memory_refusal(mesh, job_description(command) + " on " + std::to_string(vertices) + " vertices need",
                     needed, limit, largest_fitting_job(command, double(limit.bytes))));
}

/// refuses the batch before any mesh is read when the meshes that may run at the same time are estimated
/// to need more memory than the limit: the sum of the jobs' estimates over the `--jobs` largest meshes
/// to run (each job's process holds its own mesh; the supervisors and this process take a few MB).
void check_batch_memory(const std::vector<Job>& jobs, const Batch_options& options,
                        const std::string& command) {
  const Memory_limit limit = memory_limit(options.max_memory);
  if (limit.bytes == 0) return;
  struct Need {
    double bytes;
    std::size_t vertices;
    const Job* job;
  };
  std::vector<Need> needs;
  for (const Job& job : jobs) {
    if (job.is_up_to_date) continue;
    const std::size_t vertices = io::declared_vertex_count(job.mesh);
    needs.push_back(Need{job_memory(command, vertices), vertices, &job});
  }
  std::stable_sort(needs.begin(), needs.end(),
                   [](const Need& a, const Need& b) { return a.bytes > b.bytes; });
  const std::size_t at_once = std::min(needs.size(), std::size_t(std::max(1, options.jobs)));
  double needed = 0;
  for (std::size_t k = 0; k < at_once; ++k) needed += needs[k].bytes;
  if (needed <= double(limit.bytes)) return;
  std::size_t fitting = 0;  // how many of the largest fit together
  for (double sum = 0; fitting < at_once && sum + needs[fitting].bytes <= double(limit.bytes);)
    sum += needs[fitting++].bytes;
  const std::string limit_text = memory_text(double(limit.bytes)) + " (" + limit.source + ")";
  const std::string ways_out =
      "free memory or use a larger machine, or set the limit with --max-memory SIZE (0: no check)";
  const Need& largest = needs.front();
  if (fitting == 0) {
    // below a job's fixed need no decimation helps
    const std::size_t fitting_vertices = largest_fitting_job(command, double(limit.bytes));
    throw std::runtime_error(
        "batch: not started: " + largest.job->mesh + " (" + std::to_string(largest.vertices) +
        " vertices) alone needs about " + memory_text(largest.bytes) + " of memory (" +
        job_description(command) + "), but the limit is " + limit_text + "; " +
        (fitting_vertices > 0
             ? "decimate it to at most " + std::to_string(fitting_vertices) + " vertices or leave it out, "
             : std::string()) +
        ways_out);
  }
  std::string largest_meshes;
  for (std::size_t k = 0; k < std::min<std::size_t>(at_once, 3); ++k)
    largest_meshes +=
        (k ? ", " : "") + needs[k].job->mesh + " " + std::to_string(needs[k].vertices) + " vertices";
  if (at_once > 3) largest_meshes += " and " + std::to_string(at_once - 3) + " more";
  throw std::runtime_error(
      "batch: not started: " + std::to_string(at_once) + " jobs at once on the largest meshes (" +
      largest_meshes + ") need about " + memory_text(needed) + " of memory (" + job_description(command) +
      " on each), but the limit is " + limit_text + "; run at most " + std::to_string(fitting) +
      " at once (--jobs " + std::to_string(fitting) + "), " + ways_out);
}

/// the work of one mesh, in the worker process (stderr is the log): the report, then the command.
Json work(const Batch_options& options, const std::string& mesh, const std::string& output) {
  Json part = Json::object();
  const Stopwatch clock;
  io::Mesh_report report;
  std::vector<std::string> arguments = words_of(options.command);
  try {
    check_job_memory(mesh, memory_figure_name(arguments), memory_limit(options.max_memory));
    report = io::compute_mesh_report(mesh);
#if defined(__GLIBC__)
    // The report's memory back to the system before the command reads the mesh again: glibc keeps freed
    // blocks below its mmap threshold (32 MiB, main.cpp), which added ~190 B per vertex to the command's
    // peak (1M vertices, field: 1.50 GiB against 1.33 alone; 1.40 GiB with this).
    ::malloc_trim(0);
#endif
  } catch (const std::exception& error) {
    std::cerr << error_prefix << error.what() << std::endl;
    part["exit_code"] = exit_data_error;
    part["report_seconds"] = clock.seconds();
    return part;
  }
  part.update(report_fields(report));
  part["report_seconds"] = clock.seconds();
  const Stopwatch command_clock;
  int code = exit_success;
  if (arguments.front() == "info") {
    try {
      write_file_atomically(output, io::write_mesh_report_json(report) + "\n");
    } catch (const std::exception& error) {
      std::cerr << error_prefix << error.what() << std::endl;
      code = exit_data_error;
    }
  } else {
    arguments.insert(arguments.begin() + 1, {mesh, "-o", output});
    if (std::find(arguments.begin(), arguments.end(), "--threads") == arguments.end())
      arguments.insert(arguments.end(), {"--threads", std::to_string(options.threads)});
    const bool has_max_memory = std::any_of(arguments.begin(), arguments.end(), [](const std::string& word) {
      return word.rfind("--max-memory", 0) == 0;
    });
    if (!options.max_memory.empty() && !has_max_memory)
      arguments.insert(arguments.end(), {"--max-memory", options.max_memory});
    code = run_command_line(arguments);
  }
  part["exit_code"] = code;
  part["command_seconds"] = command_clock.seconds();
  std::cerr.flush();
  return part;
}

/// supervises one mesh: runs `work` in a child process, and writes its record whatever happens there.
int supervise(const Batch_options& options) {
  const std::string &mesh = options.job[0], &output = options.job[1], &record = options.job[2],
                    &log = options.job[3];
  for (const std::string& path : {output, record, log}) fs::create_directories(fs::path(path).parent_path());
  const std::string part_path = record + ".part";
  std::remove(part_path.c_str());
  const Stopwatch clock;
  std::cout.flush(), std::cerr.flush();
  const pid_t child = ::fork();
  if (child == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) ::dup2(fd, STDERR_FILENO), ::dup2(fd, STDOUT_FILENO), ::close(fd);
    int code = 0;
    try {
      write_file_atomically(part_path, work(options, mesh, output).dump());
    } catch (const std::exception& error) {
      std::cerr << error_prefix << error.what() << std::endl;
      code = exit_data_error;
    }
    std::cout.flush(), std::cerr.flush();
    ::_exit(code);
  }
  int status = 0;
  if (child < 0 || ::waitpid(child, &status, 0) != child) status = -1;
  const double seconds = clock.seconds();

  Json result = read_json(part_path);
  std::remove(part_path.c_str());
  if (!result.is_object()) result = Json::object();
  const std::string text = read_text(log);
  std::string message = last_error(text);
  if (child < 0)
    message = "could not start the job: " + std::string(std::strerror(errno));
  else if (WIFSIGNALED(status))
    message = mesh + ": the job crashed (signal " + std::to_string(WTERMSIG(status)) + ", " +
              strsignal(WTERMSIG(status)) + ")";
  const int code = result.value("exit_code", -1);
  const bool is_ok = code == exit_success && message.empty() && WIFEXITED(status);
  if (!is_ok && message.empty()) message = mesh + ": the job ended with exit code " + std::to_string(code);

  Json entry{{"mesh", mesh},
             {"output", is_ok ? output : ""},
             {"outcome", is_ok ? "ok" : "error"},
             {"message", message},
             {"exit_code", code},
             {"command", options.command},
             {"version", version},
             {"hash", content_hash(mesh)}};
  // the report's fields, null where the file could not be read
  const Json report_keys = report_fields(io::Mesh_report{});
  for (const auto& [key, value] : report_keys.items())
    entry[key] = result.contains(key) ? result[key] : Json(nullptr);
  entry["timings"] = Json{{"total", seconds},
                          {"report", result.value("report_seconds", 0.0)},
                          {"command", result.value("command_seconds", 0.0)},
                          {"stages", parse_timings(text)}};
  write_file_atomically(record, entry.dump(2) + "\n");
  return exit_success;
}

/// the columns of summary.csv: the record's fields, then its timings.
const std::vector<std::string> csv_columns{"mesh",
                                           "output",
                                           "outcome",
                                           "message",
                                           "format",
                                           "input_points",
                                           "input_polygons",
                                           "vertices",
                                           "faces",
                                           "connected_components",
                                           "boundary_loops",
                                           "non_manifold_vertices",
                                           "degenerate_faces",
                                           "duplicate_faces",
                                           "isolated_vertices",
                                           "duplicate_points",
                                           "repaired",
                                           "vertex_order_preserved",
                                           "repairs",
                                           "median_edge_length",
                                           "noise",
                                           "problems",
                                           "hash"};

/// returns `value` as a CSV field.
std::string csv_field(const Json& value) {
  std::string text;
  if (value.is_null())
    text = "";
  else if (value.is_string())
    text = value.get<std::string>();
  else
    text = value.dump();
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

/// returns the record of `job`, or an error row when it has none.
Json record_of(const Job& job, const Batch_options& options) {
  Json record = read_json(job.record);
  if (record.is_object() && record.value("mesh", "") == job.mesh) return record;
  return Json{
      {"mesh", job.mesh},           {"output", ""},
      {"outcome", "error"},         {"message", job.mesh + ": no record: the job did not run to its end"},
      {"command", options.command}, {"version", version}};
}

/// writes summary.json and summary.csv from the records of `jobs`; returns the number of failed meshes.
std::size_t collate(const std::vector<Job>& jobs, const Batch_options& options) {
  const fs::path directory = options.output;
  Json rows = Json::array();
  std::size_t failed = 0;
  std::ostringstream csv;
  for (std::size_t k = 0; k < csv_columns.size(); ++k) csv << (k ? "," : "") << csv_columns[k];
  csv << ",seconds,report_seconds,command_seconds,stage_seconds\n";
  for (const Job& job : jobs) {
    Json record = record_of(job, options);
    // paths in the summary: outputs relative to the output directory
    if (!record.value("output", "").empty())
      record["output"] = fs::path(record["output"].get<std::string>()).lexically_relative(directory).string();
    record["log"] = fs::path(job.log).lexically_relative(directory).string();
    if (record.value("outcome", "") != "ok") ++failed;
    for (std::size_t k = 0; k < csv_columns.size(); ++k)
      csv << (k ? "," : "")
          << csv_field(record.contains(csv_columns[k]) ? record[csv_columns[k]] : Json(nullptr));
    const Json timings = record.value("timings", Json::object());
    std::string stages;
    const Json stage_seconds = timings.value("stages", Json::object());
    for (const auto& [stage, seconds] : stage_seconds.items())
      stages += (stages.empty() ? "" : " ") + stage + "=" + seconds.dump();
    csv << "," << csv_field(timings.value("total", Json(nullptr))) << ","
        << csv_field(timings.value("report", Json(nullptr))) << ","
        << csv_field(timings.value("command", Json(nullptr))) << "," << csv_field(stages) << "\n";
    rows.push_back(record);
  }
  const Json summary{{"version", version},         {"command", options.command}, {"meshes", jobs.size()},
                     {"ok", jobs.size() - failed}, {"failed", failed},           {"rows", rows}};
  write_file_atomically((directory / "summary.json").string(), summary.dump(2) + "\n");
  write_file_atomically((directory / "summary.csv").string(), csv.str());
  return failed;
}

/// returns the command line of the job supervising `job`.
std::vector<std::string> job_arguments(const Job& job, const Batch_options& options) {
  std::vector<std::string> arguments{fs::read_symlink("/proc/self/exe").string(),
                                     "batch",
                                     "--job",
                                     job.mesh,
                                     job.output,
                                     job.record,
                                     job.log,
                                     "--command",
                                     options.command,
                                     "--threads",
                                     std::to_string(options.threads)};
  if (!options.max_memory.empty()) arguments.insert(arguments.end(), {"--max-memory", options.max_memory});
  return arguments;
}

/// starts `arguments` as a process; returns its id, or -1.
pid_t start(const std::vector<std::string>& arguments) {
  std::vector<char*> argv;
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (::posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

/// runs the batch of `options`.
int run_batch(Batch_options options) {
  if (!options.job.empty()) return supervise(options);
  if (options.inputs.empty() || options.output.empty())
    throw Usage_error("batch: give the inputs (folders, patterns, manifests or meshes) and -o DIRECTORY");
  const std::string command = checked_command(options);
  const Messages messages(options.is_quiet);
  if (options.threads == 0) {
    const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
    options.threads = std::max(1, cores / std::max(1, options.jobs));
  }
  std::vector<Job> jobs = make_plan(options, command);
  if (!options.is_forced) mark_up_to_date(jobs, options.command);
  if (!options.is_plan && !options.is_collate)
    check_batch_memory(jobs, options, memory_figure_name(words_of(options.command)));
  fs::create_directories(options.output);
  if (options.is_plan) {
    Json plan{{"output_directory", options.output}, {"command", options.command}, {"jobs", Json::array()}};
    for (const Job& job : jobs)
      plan["jobs"].push_back(Json{{"mesh", job.mesh},
                                  {"relative", job.relative},
                                  {"output", job.output},
                                  {"record", job.record},
                                  {"log", job.log},
                                  {"up_to_date", job.is_up_to_date},
                                  {"arguments", job_arguments(job, options)}});
    std::cout << plan.dump(2) << '\n';
    return exit_success;
  }
  std::vector<std::string> outputs;
  for (const Job& job : jobs) outputs.push_back(job.output);
  std::sort(outputs.begin(), outputs.end());
  if (const auto twin = std::adjacent_find(outputs.begin(), outputs.end()); twin != outputs.end())
    throw Usage_error("batch: two meshes would both be written to " + *twin +
                      " (same name, other extension)");

  const Stopwatch clock;
  std::size_t done = 0, ran = 0;
  const std::size_t up_to_date =
      std::size_t(std::count_if(jobs.begin(), jobs.end(), [](const Job& job) { return job.is_up_to_date; }));
  if (!options.is_collate) {
    messages.print(text("batch: ", jobs.size(), " meshes, ", up_to_date, " up to date, ",
                        jobs.size() - up_to_date, " to run (", options.command, ", ", options.jobs,
                        " jobs of ", options.threads, " threads)"));
    std::map<pid_t, const Job*> running;
    auto next = jobs.begin();
    const auto finish = [&](pid_t pid, int status) {
      const Job& job = *running.at(pid);
      running.erase(pid);
      ++done;
      const Json record = record_of(job, options);
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !record.contains("timings"))
        messages.print(text("[", done, "/", jobs.size() - up_to_date, "] ", job.relative,
                            ": the job supervisor failed"));
      else if (record.value("outcome", "") == "ok")
        messages.print(text("[", done, "/", jobs.size() - up_to_date, "] ", job.relative, ": ok in ",
                            record["timings"].value("total", 0.0), " s"));
      else
        messages.print(text("[", done, "/", jobs.size() - up_to_date, "] ", job.relative,
                            ": error: ", record.value("message", "")));
    };
    while (next != jobs.end() || !running.empty()) {
      while (next != jobs.end() && int(running.size()) < std::max(1, options.jobs)) {
        const Job& job = *next++;
        if (job.is_up_to_date) continue;
        const pid_t pid = start(job_arguments(job, options));
        if (pid < 0) {
          messages.print(job.relative + ": could not start its job");
          continue;
        }
        running[pid] = &job;
        ++ran;
      }
      if (running.empty()) continue;
      int status = 0;
      const pid_t pid = ::waitpid(-1, &status, 0);
      if (pid < 0) break;
      if (running.count(pid)) finish(pid, status);
    }
  }
  const std::size_t failed = collate(jobs, options);
  const double seconds = clock.seconds();
  std::string rate;
  if (ran > 0) {
    std::ostringstream per_minute;
    per_minute << std::fixed << std::setprecision(1) << 60.0 * double(ran) / seconds;
    rate = " (" + per_minute.str() + " meshes per minute)";
  }
  if (!options.is_collate && ran == 0)
    messages.print(
        text("batch: nothing to do: all ", jobs.size(), " meshes are up to date (--force runs them again)"));
  else if (!options.is_collate)
    messages.print(text("batch: ran ", ran, " meshes in ", seconds, " s", rate, ", skipped ", up_to_date,
                        " up to date"));
  messages.print(text("batch: ", jobs.size() - failed, " ok, ", failed, " failed; wrote ",
                      (fs::path(options.output) / "summary.csv").string(), " and summary.json"));
  return failed == 0 ? exit_success : exit_data_error;
}

}  // namespace batch

}  // namespace

Command add_batch_command(CLI::App& app) {
  auto options = std::make_shared<batch::Batch_options>();
  CLI::App* command = app.add_subcommand(
      "batch",
      "run a command over folders, glob patterns or manifests of meshes: an output tree and a summary table");
  command->add_option("inputs", options->inputs,
                      "folders (searched recursively for .ply .off .obj .stl), quoted glob patterns, "
                      "manifests (one mesh per line) or meshes");
  command->add_option("-o,--output", options->output,
                      "output directory (outputs, records/, logs/, summary.*)");
  command
      ->add_option("--command", options->command,
                   "the command and its options, e.g. \"field --base-scale 6l\" (no -o: batch names the "
                   "outputs)")
      ->capture_default_str();
  command->add_option("--format", options->format, "output extension instead of the command's, e.g. .obj");
  command->add_option("--jobs,-j", options->jobs, "meshes processed at the same time")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  command
      ->add_option("--threads", options->threads, "threads per mesh (0: the cores shared between the jobs)")
      ->check(CLI::Range(0, 4096))
      ->capture_default_str();
  command
      ->add_option("--max-memory", options->max_memory,
                   "refuse to start when the meshes run at the same time (the --jobs largest) are estimated "
                   "to need more memory than SIZE together, and each mesh's job when it alone does (e.g. "
                   "8G; default: what is available now; 0: no check); passed on to the command")
      ->type_name("SIZE")
      ->check(memory_size_validator());
  command->add_flag("--force", options->is_forced, "run every mesh, even those up to date");
  command->add_flag("--plan", options->is_plan, "print the jobs as JSON (with their command lines) and stop");
  command->add_flag("--collate", options->is_collate, "write the summary from the records, running nothing");
  command->add_flag("--quiet,-q", options->is_quiet, "print nothing on stderr but errors");
  command->add_option("--job", options->job, "")->expected(4)->group("");
  return Command{command, [options] { return batch::run_batch(*options); }};
}

}  // namespace prominent::cli
