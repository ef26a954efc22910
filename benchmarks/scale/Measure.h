#ifndef OMPL_AATSIPP_BENCHMARKS_SCALE_MEASURE_H
#define OMPL_AATSIPP_BENCHMARKS_SCALE_MEASURE_H

#include <algorithm>
#include <chrono>
#include <fstream>
#include <string>
#include <vector>

#include <malloc.h>

// Clocks and memory gauges of the scale programs (Linux, glibc).
namespace ompl_aatsipp::scale
{
    inline double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

    /**
     * Heap bytes handed out and not yet freed, MiB, including the big blocks glibc serves with mmap:
     * the memory a live planner holds, measured as a difference.
     */
    inline double heapInUseMiB()
    {
        const struct mallinfo2 m = mallinfo2();
        return static_cast<double>(m.uordblks + m.hblkhd) / (1024.0 * 1024.0);
    }

    /** Resident-set high-water mark of the process, MiB. */
    inline double peakRssMiB()
    {
        std::ifstream in("/proc/self/status");
        for (std::string line; std::getline(in, line);)
            if (line.rfind("VmHWM:", 0) == 0)
                return std::stod(line.substr(6)) / 1024.0;
        return 0.0;
    }

    /** The q-quantile (0..1) by nearest rank. */
    inline double quantile(std::vector<double> v, double q)
    {
        if (v.empty())
            return 0.0;
        std::sort(v.begin(), v.end());
        const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
        return v[std::min(k, v.size() - 1)];
    }
}

#endif
