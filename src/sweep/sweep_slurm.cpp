#include "sweep/sweep_slurm.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "files/atomic_file.hpp"
#include "sweep/sweep_run_state.hpp"

namespace crushbox {

namespace fs = std::filesystem;

namespace {

// a word for bash: single-quoted ('it'\''s')
std::string sh_quoted(const std::string& text)
{
    std::string s = "'";
    for (char c : text) s += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return s + "'";
}

std::string sbatch_header(const SweepPaths& paths, const SlurmOptions& options, const std::string& job,
                          const std::string& array, const std::string& log)
{
    std::string s = "#SBATCH --job-name=" + options.name + "-" + job + "\n";
    if (!array.empty()) s += "#SBATCH --array=" + array + "\n";
    s += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
    s += "#SBATCH --output=" + paths.sweep_dir + "/slurm/" + log + "\n";
    for (const std::string& o : options.options) s += "#SBATCH " + o + "\n";
    return s;
}

// runs a shell command; its output (stdout and stderr) and exit status
int run_command(const std::string& command, std::string& output)
{
    std::FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return -1;
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
    const int raw = pclose(pipe);
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

std::string submit(const std::string& script, const std::string& dependency)
{
    std::string output;
    const std::string command = "sbatch --parsable" + dependency + " " + sh_quoted(script);
    const int status = run_command(command, output);
    if (status == 127) throw std::runtime_error("sbatch not found: --slurm needs Slurm's sbatch on the PATH");
    const std::string id = output.substr(0, output.find_first_of(";\n"));
    if (status != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
        throw std::runtime_error("sbatch refused " + script + " (exit status " + std::to_string(status) + "): " + output);
    return id;
}

} // namespace

std::string slurm_task_script(const SweepPaths& paths, const SlurmOptions& options, bool beds, int count)
{
    const std::string job = beds ? "bed" : "runs", table = beds ? "beds.csv" : "runs.csv";
    std::string s = "#!/bin/bash\n";
    s += "# crushbox sweep " + options.name + ": " + (beds ? "the bed runs" : "the drives") +
         ", one Slurm array task per line of " + table + ".\n";
    s += "# Written and submitted by `crushbox sweep --slurm`; edit it freely. Submitted again by hand\n"
         "# (sbatch " + job + ".sbatch), finished runs are skipped and runs with a checkpoint resumed.\n";
    if (!beds) s += "# The drives read the beds: submit after bed.sbatch with --dependency=afterok:<its job id>.\n";
    s += sbatch_header(paths, options, job, "0-" + std::to_string(count - 1), "%x-%A-%a.out");
    s += "set -u\n\n";
    s += "CRUSHBOX=" + sh_quoted(options.program) + "\n";
    s += "SWEEP=" + sh_quoted(paths.sweep_dir) + "\n";
    s += "SCENARIO=" + sh_quoted(beds ? paths.bed_scenario : paths.scenario) + "\n";
    s += "TABLE=\"$SWEEP/" + table + "\"\n";
    s += std::string("BED_KEY=") + (beds ? "preparation.save_bed   # where the bed run saves its bed" : "sample.bed   # the bed the drive starts from") + "\n\n";
    s += R"SH(# this task's line: index,"folder","bed",value,... (folder and bed are quoted: they hold commas)
task=${SLURM_ARRAY_TASK_ID:?run this script with sbatch, or set SLURM_ARRAY_TASK_ID}
line=$(awk -F, -v i="$task" 'NR > 1 && $1 == i' "$TABLE")
pattern='^[0-9]+,"([^"]*)","([^"]*)",?(.*)$'
if [[ ! $line =~ $pattern ]]; then
    echo "crushbox task: no line $task in $TABLE" >&2
    exit 2
fi
dir="$SWEEP/${BASH_REMATCH[1]}"
bed=${BASH_REMATCH[2]}
IFS=, read -r -a values <<< "${BASH_REMATCH[3]}"
IFS=, read -r -a keys < <(head -n 1 "$TABLE" | cut -d, -f4-)

# the run's --set values: one thread (Slurm gives one core), the grid's, the bed file (a drive from a
# bed is not given the grid's sample.* keys: the bed is its sample)
sets=(--set solver.threads=1)
for k in "${!keys[@]}"; do
    if [ "$BED_KEY" = sample.bed ] && [ -n "$bed" ] && [[ ${keys[k]} == sample.* ]]; then continue; fi
    sets+=(--set "${keys[k]}=${values[k]}")
done
if [ -n "$bed" ]; then sets+=(--set "$BED_KEY='$SWEEP/$bed'"); fi

# a finished run (summary.yaml, no checkpoint, exit status 0 or none) is skipped; one with a checkpoint resumed
before=$(cat "$dir/)SH" + std::string(exit_status_file) + R"SH(" 2>/dev/null)
if [ -f "$dir/summary.yaml" ] && [ ! -e "$dir/state/checkpoint.txt" ] && { [ -z "$before" ] || [ "$before" = 0 ]; }; then
    echo "crushbox task: finished before: $dir"
    exit 0
fi
resume=()
if [ -e "$dir/state/checkpoint.txt" ]; then resume=(--resume); fi

mkdir -p "$dir"
"$CRUSHBOX" run "$SCENARIO" --out "$dir" --quiet "${sets[@]}" "${resume[@]}" > "$dir/)SH" + std::string(run_log_file) + R"SH(" 2>&1
status=$?
echo "$status" > "$dir/)SH" + std::string(exit_status_file) + R"SH("
echo "crushbox task: exit status $status: $dir"
exit "$status"
)SH";
    return s;
}

std::string slurm_gather_script(const SweepPaths& paths, const SlurmOptions& options)
{
    std::string s = "#!/bin/bash\n";
    s += "# crushbox sweep " + options.name + ": the tables and charts (sweep.csv, groups.csv, charts/, sweep.md)\n"
         "# once the drives have ended. Written and submitted by `crushbox sweep --slurm`.\n";
    s += sbatch_header(paths, options, "gather", "", "%x-%j.out");
    s += "\nexec " + sh_quoted(options.program) + " gather " + sh_quoted(paths.sweep_dir) + "\n";
    return s;
}

SlurmJobs submit_slurm(const SweepPaths& paths, const SlurmOptions& options, int bed_count, int run_count)
{
    const fs::path dir(paths.sweep_dir);
    fs::create_directories(dir / "slurm");
    const std::string bed_script = (dir / "bed.sbatch").string(), runs_script = (dir / "runs.sbatch").string(),
                      gather_script = (dir / "gather.sbatch").string();
    if (bed_count > 0) write_file_atomically(bed_script, slurm_task_script(paths, options, true, bed_count));
    write_file_atomically(runs_script, slurm_task_script(paths, options, false, run_count));
    write_file_atomically(gather_script, slurm_gather_script(paths, options));

    SlurmJobs jobs;
    if (bed_count > 0) jobs.bed = submit(bed_script, "");
    jobs.runs = submit(runs_script, jobs.bed.empty() ? "" : " --dependency=afterok:" + jobs.bed + " --kill-on-invalid-dep=yes");
    jobs.gather = submit(gather_script, " --dependency=afterany:" + jobs.runs);
    return jobs;
}

} // namespace crushbox
