#include "files/pvd_file.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "files/atomic_file.hpp"
#include "model/number_format.hpp"

namespace crushbox {
namespace {

// the value of attribute `name` in one XML element line, "" if absent
std::string attribute(const std::string& line, const std::string& name)
{
    const std::string key = name + "=\"";
    const std::size_t at = line.find(key);
    if (at == std::string::npos) return "";
    const std::size_t from = at + key.size(), to = line.find('"', from);
    return to == std::string::npos ? "" : line.substr(from, to - from);
}

} // namespace

std::vector<PvdEntry> read_pvd(const std::string& path)
{
    std::vector<PvdEntry> entries;
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) {
        if (line.find("<DataSet") == std::string::npos) continue;
        const std::string file = attribute(line, "file"), time = attribute(line, "timestep");
        // NNNN.vtp, after the folder the collection names it from ("frames/" or none)
        int index = -1;
        const std::size_t slash = file.rfind('/');
        const std::string name = slash == std::string::npos ? file : file.substr(slash + 1);
        if (std::sscanf(name.c_str(), "%d.vtp", &index) != 1 || time.empty()) continue;
        entries.push_back(PvdEntry{index, std::strtod(time.c_str(), nullptr)});
    }
    return entries;
}

void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries, const std::string& folder)
{
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (const PvdEntry& e : entries) {
        char file[32];
        std::snprintf(file, sizeof file, "%04d.vtp", e.index);
        out << "    <DataSet timestep=\"" << format_number(e.time_s) << "\" part=\"0\" file=\"" << folder << file << "\"/>\n";
    }
    out << "  </Collection>\n"
        << "</VTKFile>\n";
    write_file_atomically(path, out.str());
}

void add_to_pvd(const std::string& path, int index, double time_s, const std::string& folder)
{
    std::vector<PvdEntry> entries;
    for (const PvdEntry& e : read_pvd(path))
        if (e.index < index) entries.push_back(e);
    entries.push_back(PvdEntry{index, time_s});
    write_pvd(path, entries, folder);
}

} // namespace crushbox
