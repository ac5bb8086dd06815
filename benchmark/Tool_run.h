// Runs the command-line tool as a child process and reads back what it measured: the
// benchmarks time the whole tool (file reading and writing included), as users run it.
#ifndef CYLINDRICAL_BENCHMARK_TOOL_RUN_H
#define CYLINDRICAL_BENCHMARK_TOOL_RUN_H

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

struct Tool_run
{
  bool ok = false;
  std::string error;     // the tool's message when it failed
  double wall_seconds = 0;
  double peak_megabytes = 0;
  std::string json;      // the --stats-json output

  /// A number from the JSON by key, at any depth ("symmetric_stretch", "total", ...),
  /// NaN if absent or null.
  double number(const std::string& key) const
  {
    const nlohmann::json parsed = nlohmann::json::parse(json, nullptr, false);
    return number_in(parsed, key);
  }

  /// The seconds of phase `key` of the JSON's "seconds" ("height", "splits", ...), NaN if absent.
  double phase(const std::string& key) const
  {
    const nlohmann::json parsed = nlohmann::json::parse(json, nullptr, false);
    if(!parsed.is_object() || !parsed.contains("seconds"))
      return std::nan("");
    return number_in(parsed["seconds"], key);
  }

private:
  static double number_in(const nlohmann::json& j, const std::string& key)
  {
    if(!j.is_object())
      return std::nan("");
    const auto it = j.find(key);
    if(it != j.end())
      return it->is_number() ? it->get<double>() : std::nan("");
    for(const auto& child : j)
    {
      const double x = number_in(child, key);
      if(!std::isnan(x))
        return x;
    }
    return std::nan("");
  }
};

/// Runs `tool args...` with `--stats-json` into a temporary file.
inline Tool_run run_tool(const std::string& tool, std::vector<std::string> args, const std::string& scratch)
{
  Tool_run run;
  const std::string json_path = scratch + ".json", error_path = scratch + ".err";
  args.insert(args.begin(), tool);
  args.push_back("--stats-json");
  args.push_back(json_path);
  args.push_back("--quiet");
  std::remove(json_path.c_str());
  const auto start = std::chrono::steady_clock::now();
  const pid_t child = fork();
  if(child == 0)
  {
    if(!freopen(error_path.c_str(), "w", stderr))
      _exit(127);
    std::vector<char*> argv;
    for(std::string& a : args)
      argv.push_back(&a[0]);
    argv.push_back(nullptr);
    execv(tool.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  struct rusage usage;
  wait4(child, &status, 0, &usage);
  run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.peak_megabytes = usage.ru_maxrss / 1024.0;
  run.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  std::ifstream json(json_path), error(error_path);
  std::stringstream js, es;
  js << json.rdbuf();
  es << error.rdbuf();
  run.json = js.str();
  run.error = es.str();
  while(!run.error.empty() && run.error.back() == '\n')
    run.error.pop_back();
  std::remove(json_path.c_str());
  std::remove(error_path.c_str());
  return run;
}

#endif // CYLINDRICAL_BENCHMARK_TOOL_RUN_H
