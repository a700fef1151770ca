#pragma once
// Running the crushbox binary from a benchmark and reading back what a run left in its folder
// (bench/speed_accuracy.cpp): its exit status and wall time (bench_status.txt), summary.yaml, and
// crushbox's last words when it stopped early.
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace bench {

namespace fs = std::filesystem;

constexpr int exit_unhealthy = 3;   // crushbox's exit status for a run stopped by the health check

// what one run left: crushbox's numbers, or why there are none
struct Result {
    std::string status = "not run";   // ok | failed (exit 3, unhealthy) | error N | not run
    std::string message;              // crushbox's last words when not ok
    double wall_s = NAN;              // s, summary.yaml (or measured here when the run stopped early)
    double tip_N = NAN, total_N = NAN;
    double crushed = NAN;
    double max_overlap = NAN, balance_error = NAN;
    bool ok() const { return status == "ok"; }
};

inline std::string number(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.10g", v);
    return buffer;
}

inline std::string shell_quote(const std::string& s)
{
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

inline std::string read_text(const fs::path& path)
{
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// the first `key: value` of a flat reading of summary.yaml (list dashes and indentation dropped)
inline std::map<std::string, std::string> read_keys(const fs::path& path)
{
    std::map<std::string, std::string> keys;
    std::istringstream in(read_text(path));
    for (std::string line; std::getline(in, line);) {
        std::size_t start = line.find_first_not_of(" -");
        if (start == std::string::npos) continue;
        const std::size_t colon = line.find(": ", start);
        if (colon == std::string::npos) continue;
        keys.emplace(line.substr(start, colon - start), line.substr(colon + 2));
    }
    return keys;
}

inline double key_number(const std::map<std::string, std::string>& keys, const std::string& key)
{
    const auto it = keys.find(key);
    return it == keys.end() ? NAN : std::atof(it->second.c_str());
}

// the line of crushbox's output that says why it stopped
inline std::string stop_message(const fs::path& output)
{
    std::istringstream in(read_text(output));
    std::string last, flagged;
    for (std::string line; std::getline(in, line);) {
        if (line.find_first_not_of(" \r\t") == std::string::npos) continue;
        last = line;
        if (line.find("crushbox: unhealthy:") != std::string::npos || line.find("crushbox: error:") != std::string::npos)
            flagged = line;
    }
    return flagged.empty() ? last : flagged;
}

// a run's result, from what it left in its folder
inline Result collect(const fs::path& dir)
{
    Result r;
    const auto status = read_keys(dir / "bench_status.txt");
    if (!status.count("exit_status")) return r;
    const int exit_status = std::atoi(status.at("exit_status").c_str());
    r.wall_s = key_number(status, "wall_s");
    if (exit_status != 0) {
        r.status = exit_status == exit_unhealthy ? "failed" : "error " + std::to_string(exit_status);
        r.message = stop_message(dir / "output.txt");
        return r;
    }
    const auto summary = read_keys(dir / "summary.yaml");
    if (!summary.count("final_total_N")) {
        r.status = "error (no summary)";
        return r;
    }
    r.status = "ok";
    r.tip_N = key_number(summary, "final_tip_N");
    r.total_N = key_number(summary, "final_total_N");
    r.crushed = key_number(summary, "crushed");
    r.wall_s = key_number(summary, "wall_s");
    r.max_overlap = key_number(summary, "max_overlap_fraction");
    r.balance_error = key_number(summary, "force_balance_error_mean");
    return r;
}

// runs crushbox into `dir` (emptied first); its exit status and wall time go to bench_status.txt
inline void run_crushbox(const std::string& binary, const fs::path& scenario, const fs::path& dir,
                  const std::vector<std::string>& sets)
{
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string command = shell_quote(binary) + " run " + shell_quote(scenario.string()) + " --out " +
                          shell_quote(dir.string()) + " --quiet";
    for (const std::string& s : sets) command += " --set " + shell_quote(s);
    command += " > " + shell_quote((dir / "output.txt").string()) + " 2>&1";
    const auto start = std::chrono::steady_clock::now();
    const int raw = std::system(command.c_str());
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int exit_status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    std::ofstream(dir / "bench_status.txt") << "exit_status: " << exit_status << "\nwall_s: " << number(wall) << "\n";
}


} // namespace bench
