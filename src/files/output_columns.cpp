#include "files/output_columns.hpp"

#include <cctype>
#include <stdexcept>

namespace crushbox {

const std::vector<OutputFile>& output_files()
{
    static const std::vector<OutputFile> files{
        {"run.yaml",
         "the resolved scenario (every default filled in), after comment lines: the crushbox version, the physics revision, "
         "the command line, the time step and, for a run from a bed, the bed's bytes (`# sample.bed bytes N`, a 64-bit "
         "FNV-1a of the file, as a checkpoint knows its bed)",
         {}},
        {"preparation.csv",
         "one row per 0.01 s of preparation (settle, compact, unload), a row as settling ends and a last row as the top "
         "wall goes; wall forces are "
         "normal forces on the wall, >= 0",
         {{"stage", "", "settle, compact or unload"},
          {"time_s", "s", "simulated time"},
          {"top_wall_y_m", "m", "height of the top wall's lower face (empty while settling)"},
          {"top_N", "N/m", "normal force on the top wall"},
          {"bottom_N", "N/m", "normal force on the floor"},
          {"left_N", "N/m", "normal force on the left wall"},
          {"right_N", "N/m", "normal force on the right wall"},
          {"max_contact_N", "N/m", "largest contact normal force"},
          {"kinetic_J", "J/m", "kinetic energy of the discs (translation and rotation)"},
          {"particles", "", "number of discs"},
          {"balance", "", "the discs' downward force on the container's walls / their weight, mean over the last 2 ms "
                          "block (empty before the first; docs/preparation.md)"},
          {"max_speed_m_s", "m/s", "speed of the fastest disc"}}},
        {"series.csv",
         "one row per output.series_every of pile advance; forces are the vertical resistance on the pile (upward "
         "positive), averaged over the steps since the previous row",
         {{"pile", "", "the pile's name"},
          {"step", "", "step number since the start of the run (a run from a final.bed: of the run that wrote it)"},
          {"time_s", "s", "simulated time, to 10 significant digits (a sum of steps: the rest is round-off)"},
          {"depth_m", "m", "penetration below the ground surface at the pile's start, to 1e-9 m (the rest is the round-off of summed advances)"},
          {"tip_elevation_m", "m", "height of the tip above the floor"},
          {"tip_N", "N/m", "force on the tip faces"},
          {"outer_shaft_N", "N/m", "force on the outer shaft"},
          {"inner_shaft_N", "N/m", "force on the inner shaft (open piles, polygon faces)"},
          {"total_N", "N/m", "tip + outer shaft + inner shaft"},
          {"particles", "", "number of discs"},
          {"crushed", "", "discs broken since this pile started"},
          {"max_generation", "", "highest crushing generation present"},
          {"wall_s", "s", "wall-clock time since the start of the run"},
          {"speed_m_s", "m/s", "the pile's speed over the row: its move / the simulated time since the previous row, to 10 significant digits"},
          {"deep_overlaps", "", "loaded disc-disc contacts at the row's step overlapping more than the smaller radius "
                                "(docs/health.md)"},
          {"kinetic_J", "J/m", "kinetic energy of the discs at the row's step (translation and rotation, their true masses), "
                               "as in preparation.csv: how far the bed is from rest"}}},
        {"crush_events.csv",
         "one row per breakage; position, radius, coordination and forces are the parent's, generation that of the "
         "fragments made",
         {{"step", "", "step of the breakage"},
          {"pile", "", "the pile being driven (empty during preparation)"},
          {"depth_m", "m", "that pile's depth"},
          {"parent_id", "", "id of the disc that broke"},
          {"generation", "", "generation of the fragments (the parent's + 1)"},
          {"x_m", "m", "parent's centre, x"},
          {"y_m", "m", "parent's centre, y"},
          {"radius_m", "m", "parent's radius"},
          {"coordination", "", "parent's loaded contacts"},
          {"max_force_N", "N/m", "largest normal force on the parent, P1"},
          {"sigma_t_Pa", "Pa", "2 P1 / (pi D L)"},
          {"strength_Pa", "Pa", "sigma_max of the parent's size"},
          {"fragments", "", "fragments created (smaller ones, and any that would lie wholly inside a pile, join the fines)"},
          {"fines_kg", "kg", "mass lost to fines by this breakage, for discs material.thickness thick (1 m by default: kg per metre)"},
          {"cause", "", "brazilian: the paper's rule broke the parent into its fragments; pile: the parent lay whole inside a pile, loaded past its strength, and went to fines (docs/breakage.md)"}}},
        {"particles_final.csv",
         "every disc at the end of the run",
         {{"id", "", "particle id (never reused)"},
          {"x_m", "m", "centre, x"},
          {"y_m", "m", "centre, y"},
          {"radius_m", "m", "radius"},
          {"generation", "", "0 for an original disc, parent + 1 for a fragment"},
          {"vx_m_s", "m/s", "velocity, x"},
          {"vy_m_s", "m/s", "velocity, y"},
          {"omega_rad_s", "rad/s", "angular velocity"},
          {"coordination", "", "contacts that carried a normal force in the last step"},
          {"max_force_N", "N/m", "largest normal force of the last step"}}},
        {"final.bed",
         "the run's end state as a bed (format crushbox-bed 4): discs, the soft method's shear springs, the step and "
         "time, every pile where it stopped and the figures of each one's drive, box2d's averaged breakage loads; a scenario whose sample.bed is this file goes on from here with those "
         "piles held in place (docs/beds-and-resume.md)",
         {}},
        {"summary.yaml",
         "per pile (a list under `piles`) the figures of its drive, then the run's totals (a run from a final.bed lists "
         "the bed's piles first, with the figures of the run that drove them, then the piles it drives)",
         {{"name", "", "the pile's name"},
          {"held", "", "true for a pile of the sample's final.bed, driven by the run that wrote it: its figures are that "
                       "run's (left out for a pile driven here, and the pile left out where the bed does not carry its "
                       "figures, a final.bed of crushbox before bed format 4)"},
          {"final_tip_N", "N/m", "tip force, mean over the last output.final_average of advance"},
          {"final_outer_shaft_N", "N/m", "outer shaft force, same mean"},
          {"final_inner_shaft_N", "N/m", "inner shaft force, same mean"},
          {"final_total_N", "N/m", "total force, same mean"},
          {"depth_m", "m", "final depth"},
          {"steps", "", "steps of this drive (at the top level: of the whole run; a run from a final.bed counts its own)"},
          {"particles_start", "", "discs when the drive started"},
          {"particles_end", "", "discs when it ended"},
          {"crushed", "", "discs broken during the drive"},
          {"max_generation", "", "highest generation at the end of the drive"},
          {"generation_counts", "", "discs per generation (list, index = generation)"},
          {"ground_heave_m", "m", "rise of the ground 1 to 3 pile widths either side of the axis"},
          {"speed_m_s", "m/s", "the pile's speed (piles[].speed, or advance_per_step / solver.time_step)"},
          {"tip_ratio", "", "a pile with to_tip_of: its final_tip_N over that of the pile it follows, driven in the same "
                            "run or held with its figures (the paper's second pile: 1.78); left out where that pile's force is 0"},
          {"outer_shaft_ratio", "", "the same for final_outer_shaft_N (the paper: 3.33)"},
          {"total_ratio", "", "the same for final_total_N"},
          {"inertial_number", "", "(speed / B) d / sqrt(p / rho) over the final average: B the pile's outer width, d the "
                                  "mean disc diameter at the end, p the tip force / B, rho the density; quasi-static "
                                  "below about 1e-3 (docs/pile-speed.md); .inf when the tip carries nothing"},
          {"time_step_s", "s", "the time step in force at the end (time_step: auto chooses it again when fragments appear)"},
          {"wall_s", "s", "wall-clock time of the run"},
          {"steps_per_s", "1/s", "steps per second of wall-clock time"},
          {"fines_kg", "kg", "mass lost to fines, for discs material.thickness thick (1 m by default: kg per metre)"},
          {"escaped_discs", "", "discs removed after going over the top of a side wall (thrown out by a crush near the "
                                "surface, docs/health.md)"},
          {"escaped_kg", "kg", "their mass, for discs material.thickness thick"},
          {"max_overlap_fraction", "", "deepest disc-disc overlap seen, fraction of the smaller radius"},
          {"deep_overlaps_max", "", "the most disc-disc contacts deeper than the smaller radius at any one step"},
          {"force_balance_error_mean", "",
           "vertical balance of the container over each series row, |walls' downward force - weight - piles' resistance| / "
           "(weight + piles' resistance), mean over the rows"},
          {"force_balance_error_max", "", "the largest row of the same"},
          {"profile_s", "s", "wall-clock time per stage of the step: solve, gather, break, rebuild (at checkpoint steps)"},
          {"unsettled_stages", "", "preparation stages (settle, unload) that ended on their time limit before the bed "
                                   "was at rest (docs/preparation.md); [] when none"},
          {"threaded_steps", "",
           "steps whose contact forces were summed on solver.threads threads (soft, from solver.threads_from candidate "
           "pairs; the files are the same either way)"},
          {"stopped", "", "only when the health check stopped the run: {step, reason}"}}},
        {"frames/NNNN.vtp",
         "ParaView PolyData at each output.frames_at depth, every output.frames_every of advance and at the end: discs as points (arrays radius [m], "
         "generation, velocity [m/s], max_force_N [N/m], id), contacts as lines (normal_N [N/m]), piles and walls as "
         "polylines",
         {}},
        {"frames/frames.pvd",
         "ParaView collection of the frames/NNNN.vtp, each at its simulated time (s): File > Open frames/frames.pvd "
         "opens the run as one time series",
         {}},
        {"frames.pvd",
         "the same collection at the run's top, each frame named frames/NNNN.vtp from there", {}},
        {"frames/NNNN.png, forces_NNNN.png, velocity_NNNN.png",
         "snapshots at the same moments: discs coloured by crushing generation, force chains (line width by force), "
         "velocity vectors, zoomed on the piles",
         {}},
        {"movie.mp4",
         "crushbox render DIR --movie: the frames' generation pictures (frames/NNNN.png) as an H.264 film, 10 frames a "
         "second; output.frames_every sets how many there are; drive.mp4 is a second name of the same file",
         {}},
        {"charts/forces.png, charts/particles.png",
         "resistance (tip, shaft, total; N/m) and number of particles against depth", {}},
        {"state/", "checkpoints for --resume (removed when the run finishes)", {}},
    };
    return files;
}

std::vector<std::string> csv_columns(const std::string& file)
{
    for (const OutputFile& f : output_files())
        if (f.name == file) {
            std::vector<std::string> names;
            for (const OutputColumn& c : f.columns) names.push_back(c.name);
            return names;
        }
    throw std::logic_error("no output file " + file);
}

std::string output_reference_markdown()
{
    std::string md =
        "# Output files\n"
        "\n"
        "<!-- written by `crushbox keys output` (make docs); edit src/files/output_columns.cpp, not this file -->\n"
        "\n"
        "What `crushbox run` writes into its output folder (`--out DIR`, else `output.directory`, else\n"
        "`runs/<name>`). Rows are written as they are produced and flushed, so a killed run keeps what\n"
        "it had. Discs are `material.thickness` thick (1 m by default): every force is N per metre of\n"
        "thickness (N/m) and every energy J/m.\n";
    for (const OutputFile& f : output_files()) {
        std::string meaning = f.meaning;
        meaning[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(meaning[0])));
        md += "\n## `" + std::string(f.name) + "`\n\n" + meaning + ".\n";
        if (f.columns.empty()) continue;
        md += "\n| column | unit | meaning |\n|---|---|---|\n";
        for (const OutputColumn& c : f.columns)
            md += "| `" + std::string(c.name) + "` | " + c.unit + " | " + c.meaning + " |\n";
    }
    return md;
}

} // namespace crushbox
