#ifndef OMPL_AATSIPP_ONLINE_SRC_RANDOM_H
#define OMPL_AATSIPP_ONLINE_SRC_RANDOM_H

#include <cmath>
#include <cstdint>

// Private to the library's sources: a seeded generator whose numbers are the same with every
// standard library (std::uniform_real_distribution's are not specified).
namespace ompl_aatsipp::online::detail
{
    /** SplitMix64: a stream of 64-bit numbers from a seed. */
    class Random
    {
    public:
        explicit Random(std::uint64_t seed) : state_(seed) {}
        std::uint64_t next()
        {
            std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
            z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
            z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
            return z ^ (z >> 31);
        }
        /** Uniform in [0, 1). */
        double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
        double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
        /** Uniform in the disk of radius r around the origin. */
        void inDisk(double r, double &x, double &y)
        {
            const double rho = r * std::sqrt(uniform()), phi = 6.283185307179586 * uniform();
            x = rho * std::cos(phi);
            y = rho * std::sin(phi);
        }

    private:
        std::uint64_t state_;
    };

    /** A seed of its own for each user of one seed (world, sensor, ...). */
    inline std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t salt)
    {
        Random r(seed ^ (salt * 0xd1b54a32d192ed03ull));
        return r.next();
    }
}

#endif
