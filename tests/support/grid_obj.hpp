// A grid of n x n quads (2 n^2 triangles, heights varying) written as an OBJ file: big enough
// that a load reports its progress often. For the OBJ loader's tests and the CLI's.
#pragma once

#include <filesystem>
#include <fstream>

namespace phonglab::testing_obj {

inline void write_grid_obj(const std::filesystem::path& path, int n) {
    std::ofstream out{path};
    for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) out << "v " << i << ' ' << j << ' ' << (i * j) % 7 << '\n';
    }
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            const int a = j * (n + 1) + i + 1, b = a + 1, c = a + n + 1, d = c + 1;
            out << "f " << a << ' ' << b << ' ' << d << "\nf " << a << ' ' << d << ' ' << c << '\n';
        }
    }
}

}  // namespace phonglab::testing_obj
