// libFuzzer target: bed file text in -> parse_bed. InputError is the only allowed way out.
#include <cstdint>
#include <string>

#include "files/bed_file.hpp"
#include "model/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    try {
        (void)crushbox::parse_bed("fuzz.bed", std::string(reinterpret_cast<const char*>(data), size));
    } catch (const crushbox::InputError&) {
    }
    return 0;
}
