#include "run/movie.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "model/input_error.hpp"

extern char** environ;

namespace crushbox {
namespace {

namespace fs = std::filesystem;

// the frame numbers of DIR/frames/NNNN.png (the generation pictures, not forces_ or velocity_)
std::vector<int> picture_numbers(const fs::path& frames)
{
    std::vector<int> numbers;
    std::error_code ec;
    if (!fs::is_directory(frames, ec)) return numbers;
    for (const fs::directory_entry& e : fs::directory_iterator(frames, ec)) {
        const std::string stem = e.path().stem().string();
        if (e.path().extension() == ".png" && stem.size() == 4 &&
            std::all_of(stem.begin(), stem.end(), [](char c) { return c >= '0' && c <= '9'; }))
            numbers.push_back(std::stoi(stem));
    }
    std::sort(numbers.begin(), numbers.end());
    return numbers;
}

// `program` found on PATH, or ""
std::string on_path(const std::string& program)
{
    const char* path = std::getenv("PATH");
    std::string dirs = path ? path : "/usr/bin:/bin";
    for (std::size_t from = 0; from <= dirs.size();) {
        const std::size_t colon = std::min(dirs.find(':', from), dirs.size());
        const fs::path candidate = fs::path(dirs.substr(from, colon - from)) / program;
        std::error_code ec;
        if (colon > from && fs::is_regular_file(candidate, ec)) return candidate.string();
        from = colon + 1;
    }
    return "";
}

// runs argv[0] with argv, its output into `log`; returns its exit status (-1: it did not start or was killed)
int run_program(const std::vector<std::string>& argv, const std::string& log)
{
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&files, 1, 2);
    pid_t pid = 0;
    const int started = posix_spawn(&pid, args[0], &files, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    if (started != 0) return -1;
    int status = 0;
    if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
    return WEXITSTATUS(status);
}

std::string text_of(const std::string& path)
{
    std::string text;
    if (std::FILE* f = std::fopen(path.c_str(), "r")) {
        char buffer[4096];
        while (std::size_t n = std::fread(buffer, 1, sizeof buffer, f)) text.append(buffer, n);
        std::fclose(f);
    }
    return text;
}

} // namespace

int make_movie(const std::string& dir)
{
    const fs::path root(dir);
    const std::vector<int> numbers = picture_numbers(root / "frames");
    if (numbers.empty())
        throw InputError(Problem{dir, 0, 0, "", "no frames/NNNN.png to make a movie of (a run with output.images true saves "
                                                "them at output.frames_at and every output.frames_every of drive)"});
    for (std::size_t i = 0; i < numbers.size(); ++i)
        if (numbers[i] != int(i))
            throw InputError(Problem{dir, 0, 0, "", "frames/" + std::to_string(i) + " is missing (the pictures must be numbered 0 to " +
                                                    std::to_string(numbers.size() - 1) + ")"});
    const std::string ffmpeg = on_path("ffmpeg");
    if (ffmpeg.empty())
        throw std::runtime_error("render --movie needs ffmpeg, which is not installed (Debian: sudo apt-get install ffmpeg; "
                                 "other systems: their ffmpeg package, on PATH)");
    const std::string out = (root / "movie.mp4").string();
    const std::string partial = (root / ".movie.partial.mp4").string();
    const std::string log = (root / ".movie.ffmpeg.log").string();
    const std::string fps = std::to_string(movie_frames_per_s);
    // even width and height for yuv420p; one frame per picture
    const int status = run_program({ffmpeg, "-nostdin", "-hide_banner", "-loglevel", "error", "-y", "-framerate", fps,
                                    "-start_number", "0", "-i", (root / "frames" / "%04d.png").string(), "-vf",
                                    "pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                                    "-r", fps, partial},
                                   log);
    const std::string said = text_of(log);
    std::error_code ec;
    fs::remove(log, ec);
    if (status != 0) {
        fs::remove(partial, ec);
        throw std::runtime_error("ffmpeg failed (exit " + std::to_string(status) + ") making " + out + (said.empty() ? "" : ": " + said));
    }
    fs::rename(partial, out);
    // the same film as drive.mp4, the name it also answers to: a second name of the file (a copy where
    // the file system has no hard links)
    const fs::path also = root / "drive.mp4";
    fs::remove(also, ec);
    fs::create_hard_link(out, also, ec);
    if (ec) fs::copy_file(out, also, fs::copy_options::overwrite_existing);
    return int(numbers.size());
}

} // namespace crushbox
