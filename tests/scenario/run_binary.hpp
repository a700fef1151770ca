#pragma once
// Runs the real crushbox binary and reads what it wrote: the scenario tests' only way in.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <sstream>
#include <string>
#include <vector>

namespace scenario_test {

struct Result {
    int status = -1;
    std::string output;   // stdout and stderr together
};

// a shell command's exit status and its stdout and stderr together
inline Result run_command(const std::string& command_line)
{
    const std::string command = command_line + " 2>&1";
    Result r;
    std::FILE* pipe = popen(command.c_str(), "r");
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) r.output.append(buffer, n);
    const int raw = pclose(pipe);
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;   // -1: killed by a signal
    return r;
}

// `env`: VAR=VALUE assignments for the command
inline Result run_crushbox(const std::string& args, const std::string& env = "")
{
    return run_command(env + (env.empty() ? "" : " ") + std::string(CRUSHBOX_BIN) + " " + args);
}

inline std::string source(const std::string& relative) { return std::string(CRUSHBOX_SOURCE_DIR) + "/" + relative; }

// a fresh, empty folder for one test's output, in the build folder (build/test_runs/), so that two
// builds' suites running at once (a checkout's and a clone's, or the sanitizer build's) never share one
inline std::string fresh_dir(const std::string& name)
{
    const std::filesystem::path dir = std::filesystem::path(CRUSHBOX_TEST_DIR) / ("crushbox_test_" + name);
    std::filesystem::remove_all(dir);
    return dir.string();
}

inline std::string write_file(const std::string& path, const std::string& text)
{
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream(path) << text;
    return path;
}

inline std::string read_text(const std::string& path)
{
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// a CSV file as column name -> values (numbers; text cells read as 0) and the raw text cells
struct Table {
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> rows;
    std::size_t col(const std::string& name) const
    {
        for (std::size_t i = 0; i < columns.size(); ++i)
            if (columns[i] == name) return i;
        throw std::runtime_error("no column " + name);
    }
    double num(std::size_t row, const std::string& name) const { return std::atof(rows.at(row).at(col(name)).c_str()); }
    std::size_t size() const { return rows.size(); }
};

inline Table read_csv(const std::string& path)
{
    Table t;
    std::ifstream in(path);
    std::string line;
    auto split = [](const std::string& s) {
        std::vector<std::string> cells;
        std::stringstream ss(s);
        for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
        if (!s.empty() && s.back() == ',') cells.push_back("");
        return cells;
    };
    if (std::getline(in, line)) t.columns = split(line);
    while (std::getline(in, line))
        if (!line.empty()) t.rows.push_back(split(line));
    return t;
}

// a CSV file's text without one column (wall time differs between runs)
inline std::string without_column(const std::string& path, const std::string& column)
{
    const Table t = read_csv(path);
    const std::size_t skip = t.col(column);
    std::string s;
    for (const auto& row : t.rows) {
        for (std::size_t i = 0; i < row.size(); ++i)
            if (i != skip) s += row[i] + ",";
        s += "\n";
    }
    return s;
}

// starts crushbox with `args` in the background, its stderr into `log`; returns its pid
inline pid_t spawn(const std::vector<std::string>& args, const std::string& log)
{
    const pid_t pid = fork();
    if (pid == 0) {
        std::vector<char*> argv{const_cast<char*>(CRUSHBOX_BIN)};
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        (void)!std::freopen(log.c_str(), "w", stderr);
        execv(CRUSHBOX_BIN, argv.data());
        _exit(127);
    }
    return pid;
}

// the number after the first `marker` in `text`: summary.yaml's " final_total_N: " (pile 0's),
// "\nsteps: " (a run total) or "rebuild: " (inside profile_s); throws when the marker is missing
inline double number_after(const std::string& text, const std::string& marker)
{
    const std::size_t at = text.find(marker);
    if (at == std::string::npos) throw std::runtime_error("no '" + marker + "' in the text read");
    return std::atof(text.c_str() + at + marker.size());
}

// the step of the checkpoint written in run folder `out` (its "run <step> ..." line), -1 when none
inline long long checkpoint_step(const std::string& out)
{
    std::ifstream in(out + "/state/checkpoint.txt");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("run ", 0) == 0) return std::atoll(line.c_str() + 4);
    return -1;
}

// runs crushbox with `args` and kills it with SIGKILL from outside, as an out-of-memory killer or a
// lost node would, as soon as run folder `out` holds a checkpoint of step `step` or later (the
// checkpoint is written atomically; it is looked at every millisecond). Returns the checkpoint's
// step, or -1 when the run ended first.
inline long long kill_after_checkpoint(const std::vector<std::string>& args, const std::string& out, long long step)
{
    const pid_t pid = spawn(args, out + ".log");
    int status = 0;
    for (;;) {
        if (waitpid(pid, &status, WNOHANG) == pid) return -1;
        if (checkpoint_step(out) >= step) break;
        usleep(1000);
    }
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return checkpoint_step(out);
}

} // namespace scenario_test
