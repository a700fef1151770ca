// A run seen by other programs (docs/outputs.md): `crushbox render DIR --movie` makes an MP4 that
// ffprobe decodes frame by frame, and ParaView's own reader classes (VTK's vtkXMLPolyDataReader,
// Debian's python3-vtk9, through tools/vtk_read_frames.py) open frames/frames.pvd (and the run's
// frames.pvd) and every frame it lists
// with the discs, contacts and arrays crushbox wrote. `make test` installs ffmpeg and python3-vtk9.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cstdio>

#include "files/pvd_file.hpp"
#include "files/vtp_writer.hpp"
#include "run_binary.hpp"

using namespace scenario_test;
namespace fs = std::filesystem;

namespace {

// tiny_drive with a frame every 0.5 cm of advance and at 1 cm: 6 frames (test_pictures.cpp says why)
std::string run_with_frames(const std::string& name, const std::string& sets)
{
    const std::string out = fresh_dir(name + "_" + std::to_string(getpid()));
    const Result r = run_crushbox("run " + source("tests/scenario/files/tiny_drive.yaml") + " --quiet --out " + out +
                                  " --set output.frames_at=[0.01] --set output.frames_every=0.005 " + sets);
    INFO(r.output);
    REQUIRE(r.status == 0);
    return out;
}

bool installed(const std::string& path) { return access(path.c_str(), X_OK) == 0; }

// the lines a command prints (stdout only)
std::vector<std::string> lines_of(const std::string& command)
{
    std::vector<std::string> lines;
    std::FILE* pipe = popen(command.c_str(), "r");
    char buffer[4096];
    std::string text;
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) text.append(buffer, n);
    pclose(pipe);
    std::stringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::vector<std::string> split(const std::string& line, char by)
{
    std::vector<std::string> fields;
    std::stringstream in(line);
    for (std::string f; std::getline(in, f, by);) fields.push_back(f);
    return fields;
}

} // namespace

TEST_CASE("movie: render --movie joins the frames' pictures into movie.mp4, one video frame per picture")
{
    if (!installed("/usr/bin/ffprobe")) {
        std::printf("CRUSHBOX-SKIP: ffmpeg is not installed (make test installs it)\n");
        return;
    }
    const std::string out = run_with_frames("movie", "--set output.images=true");
    REQUIRE(fs::exists(out + "/frames/0005.png"));
    REQUIRE_FALSE(fs::exists(out + "/frames/0006.png"));
    const Result made = run_crushbox("render " + out + " --movie");
    INFO(made.output);
    REQUIRE(made.status == 0);
    CHECK(made.output.find("movie.mp4 (6 frames, 10 a second)") != std::string::npos);
    CHECK_FALSE(fs::exists(out + "/.movie.partial.mp4"));
    // drive.mp4: the same file under the name it also answers to
    REQUIRE(fs::exists(out + "/drive.mp4"));
    CHECK(fs::equivalent(out + "/drive.mp4", out + "/movie.mp4"));
    // decoded by ffprobe: H.264, the pictures' 900 x 900 pixels, 6 frames
    const std::vector<std::string> probe = lines_of("/usr/bin/ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                                    "stream=codec_name,width,height,nb_read_frames -of csv=p=0 " + out + "/movie.mp4");
    REQUIRE(probe.size() == 1);
    CHECK(probe[0] == "h264,900,900,6");

    // without ffmpeg on PATH: exit 1, the message says how to install it, no movie left behind
    fs::remove(out + "/movie.mp4");
    fs::remove(out + "/drive.mp4");
    const Result missing = run_crushbox("render " + out + " --movie", "PATH=/nonexistent");
    CHECK(missing.status == 1);
    CHECK(missing.output.find("render --movie needs ffmpeg, which is not installed (Debian: sudo apt-get install ffmpeg") !=
          std::string::npos);
    CHECK_FALSE(fs::exists(out + "/movie.mp4"));
    CHECK_FALSE(fs::exists(out + "/drive.mp4"));
}

TEST_CASE("movie: no pictures to join is an error that says how to get them, and --movie belongs to render")
{
    const std::string out = run_with_frames("movie_none", "--set output.vtk=true");
    // the frames are there as .vtp; render draws their pictures first, so the movie has them all
    if (installed("/usr/bin/ffprobe")) CHECK(run_crushbox("render " + out + " --movie --quiet").status == 0);
    fs::remove_all(out + "/frames");
    const Result none = run_crushbox("render " + out + " --movie");
    CHECK(none.status == 2);   // the folder lacks what --movie needs: bad input (docs/command-line.md)
    CHECK(none.output.find("no frames/NNNN.png to make a movie of") != std::string::npos);
    CHECK(run_crushbox("run " + source("tests/scenario/files/tiny_drive.yaml") + " --movie").status == 2);
}

TEST_CASE("vtk: ParaView's reader classes open frames/frames.pvd, and frames.pvd, and each frame with the discs, contacts and arrays written")
{
    if (!installed("/usr/bin/python3") || std::system("/usr/bin/python3 -c 'import vtkmodules.vtkIOXML' 2>/dev/null") != 0) {
        std::printf("CRUSHBOX-SKIP: python3-vtk9 is not installed (make test installs it)\n");
        return;
    }
    const std::string out = run_with_frames("vtk_reader", "--set output.vtk=true");
    const std::vector<crushbox::PvdEntry> pvd = crushbox::read_pvd(out + "/frames/frames.pvd");
    REQUIRE(pvd.size() == 6);
    // the run's folder reads frames/frames.pvd; each collection names its frames from its own folder
    for (const auto& [collection, folder] : {std::pair<std::string, std::string>{out, ""}, {out + "/frames.pvd", "frames/"}}) {
        CAPTURE(collection);
        const std::vector<std::string> read = lines_of("/usr/bin/python3 " + source("tools/vtk_read_frames.py") + " " + collection);
        REQUIRE(read.size() == pvd.size());
        for (std::size_t i = 0; i < read.size(); ++i) {
            CAPTURE(read[i]);
            const std::vector<std::string> f = split(read[i], '\t');
            REQUIRE(f.size() == 8);
            char name[32];
            std::snprintf(name, sizeof name, "%04d.vtp", int(i));
            CHECK(f[1] == folder + name);
            const crushbox::Frame frame = crushbox::read_vtp(out + "/frames/" + name);
            CHECK(std::stod(f[0]) == frame.time_s);                       // the collection's time of the frame
            CHECK(std::stoul(f[3]) == frame.discs.size());                // one vertex cell per disc
            CHECK(std::stoul(f[4]) == frame.contacts.size());             // one line per contact
            CHECK(std::stoul(f[5]) == frame.lines.size());                // container and pile outlines
            CHECK(f[6] == "generation,id,max_force_N,radius,velocity");
            CHECK(f[7] == "kind,normal_N");
        }
    }
    const std::vector<std::string> read = lines_of("/usr/bin/python3 " + source("tools/vtk_read_frames.py") + " " + out);
    CHECK(std::stoul(split(read[0], '\t')[3]) > 100);
}
