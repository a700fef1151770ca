// libFuzzer target: scenario text in -> load_scenario + check_scenario (+ the resolved YAML that
// `crushbox check` prints). The only allowed way out besides success is InputError (exit status 2);
// any other exception, a crash or a sanitizer report is a finding (tests/fuzz/README.md).
#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

#include "input/scenario_check.hpp"
#include "model/input_error.hpp"
#include "yaml/yaml_scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    // the loader reads a file: one per process, rewritten for each input
    static const std::string path = "/tmp/crushbox-fuzz-scenario-" + std::to_string(getpid()) + ".yaml";
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    try {
        crushbox::SourceMap where;
        std::vector<crushbox::Problem> problems;
        const crushbox::Scenario s = crushbox::load_scenario(path, {}, where, problems);
        for (crushbox::Problem& p : crushbox::check_scenario(s, where)) problems.push_back(std::move(p));
        if (problems.empty()) (void)crushbox::scenario_to_yaml(s);
    } catch (const crushbox::InputError&) {
    }
    return 0;
}
