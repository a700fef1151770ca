// series.csv as a study keeps it (sweep/study_series.hpp): each decimal number to 9 significant
// digits, every other field as it was.
#include <doctest/doctest.h>

#include <string>

#include "sweep/study_series.hpp"

using namespace crushbox;

TEST_CASE("study series: decimals to 9 significant digits, names, counts and the header as they were")
{
    // a header and a row as a quasi-static drive wrote them (studies/paper/shapes_quasi_static)
    const std::string run =
        "pile,step,time_s,depth_m,tip_N,total_N,particles,wall_s,speed_m_s,kinetic_J\n"
        "flat,1067000,2.134,0.424,4353.781582559516,17337.453052924968,8274,855.265672221,0.2,1.7766655631645567\n"
        "flat,1067500,2.135,0.425,-3.0000000000000004e-05,1.2345678951e+22,8275,,0.2,0\n";
    // 17337.453052924968 to 9 digits is 17337.4531 (its 10th digit 5, then 2: rounded up);
    // 1.7766655631645567 is 1.77666556 (then 3: down); 855.265672221 is 855.265672
    const std::string kept =
        "pile,step,time_s,depth_m,tip_N,total_N,particles,wall_s,speed_m_s,kinetic_J\n"
        "flat,1067000,2.134,0.424,4353.78158,17337.4531,8274,855.265672,0.2,1.77666556\n"
        "flat,1067500,2.135,0.425,-3e-05,1.2345679e+22,8275,,0.2,0\n";
    CHECK(study_series_text(run) == kept);
    CHECK(study_series_text(kept) == kept);   // twice: the same text
    CHECK(study_series_text(run).size() < run.size());
}

TEST_CASE("study series: a field that is not a whole number text stays, and so does a last line without a newline")
{
    // a quoted name with a comma splits into two fields, neither of which reads whole as a number
    CHECK(study_series_text("\"p,1.23456789012\",0.30000000000000004") == "\"p,1.23456789012\",0.3");
    CHECK(study_series_text("1.5x,e,-,nan\r\n") == "1.5x,e,-,nan\r\n");
    CHECK(study_series_text("") == "");
}
