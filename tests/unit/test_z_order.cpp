// Tests of the Z-order curve (src/model/z_order.hpp) that orders the soft engine's new proxies.
#include "model/z_order.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using crushbox::z_order;
using crushbox::z_order_index;

TEST_CASE("z_order_index interleaves x into the even bits and y into the odd ones")
{
    // by hand: x = 0b1, y = 0 -> 0b01; x = 0, y = 0b1 -> 0b10; x = y = 0b11 -> 0b1111;
    // x = 0b10, y = 0b01 -> bits x1 y0 at 2 and 1: 0b0110
    CHECK(z_order_index(0, 0) == 0u);
    CHECK(z_order_index(1, 0) == 1u);
    CHECK(z_order_index(0, 1) == 2u);
    CHECK(z_order_index(3, 3) == 15u);
    CHECK(z_order_index(2, 1) == 6u);
    // the 16 bits of each: all of x fill the even bits of 32, all of y the odd ones
    CHECK(z_order_index(0xFFFF, 0) == 0x55555555u);
    CHECK(z_order_index(0, 0xFFFF) == 0xAAAAAAAAu);
    CHECK(z_order_index(0xFFFF, 0xFFFF) == 0xFFFFFFFFu);
    // only the low 16 bits count
    CHECK(z_order_index(0x10001, 0) == 1u);
}

TEST_CASE("z_order visits the quadrants of the points' box in Z order, each quadrant whole")
{
    // a 4 x 4 grid of points, listed row by row from the top: the curve takes the lower left
    // quadrant, then the lower right, the upper left, the upper right (the letter Z, y up)
    std::vector<Eigen::Vector2d> points;
    for (int row = 3; row >= 0; --row)
        for (int col = 0; col < 4; ++col) points.emplace_back(0.01 * col, 0.01 * row);
    const std::vector<std::size_t> order = z_order(points);
    REQUIRE(order.size() == points.size());
    auto quadrant = [&](std::size_t i) { return int(points[i].x() > 0.015) + 2 * int(points[i].y() > 0.015); };
    for (std::size_t k = 0; k < order.size(); ++k) CHECK(quadrant(order[k]) == int(k / 4));
    // within the first quadrant the same pattern one level down: (0,0), (1,0), (0,1), (1,1)
    CHECK(points[order[0]].isApprox(Eigen::Vector2d(0.00, 0.00)));
    CHECK(points[order[1]].isApprox(Eigen::Vector2d(0.01, 0.00)));
    CHECK(points[order[2]].isApprox(Eigen::Vector2d(0.00, 0.01)));
    CHECK(points[order[3]].isApprox(Eigen::Vector2d(0.01, 0.01)));
}

TEST_CASE("z_order is a permutation, keeps ties in index order and survives degenerate input")
{
    CHECK(z_order({}).empty());
    // one point, and points all in one place: every index once, in index order
    CHECK(z_order({Eigen::Vector2d(0.3, 0.2)}) == std::vector<std::size_t>{0});
    const std::vector<Eigen::Vector2d> same(5, Eigen::Vector2d(0.1, 0.1));
    CHECK(z_order(same) == std::vector<std::size_t>{0, 1, 2, 3, 4});
    // points on a vertical line (no extent in x): ordered by y alone
    const std::vector<Eigen::Vector2d> line{{0.2, 0.3}, {0.2, 0.1}, {0.2, 0.2}};
    CHECK(z_order(line) == std::vector<std::size_t>{1, 2, 0});
    // a NaN coordinate (the health check's case) does not throw or drop a point
    const std::vector<Eigen::Vector2d> with_nan{{0.0, 0.0}, {std::nan(""), 0.5}, {1.0, 1.0}};
    std::vector<std::size_t> order = z_order(with_nan);
    std::sort(order.begin(), order.end());
    CHECK(order == std::vector<std::size_t>{0, 1, 2});
}
