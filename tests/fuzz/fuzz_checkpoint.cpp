// libFuzzer target: checkpoint text in -> parse_checkpoint. InputError is the only allowed way out.
#include <cstdint>
#include <sstream>
#include <string>

#include "model/input_error.hpp"
#include "run/checkpoint.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    try {
        (void)crushbox::parse_checkpoint(in, "fuzz/checkpoint.txt");
    } catch (const crushbox::InputError&) {
    }
    return 0;
}
