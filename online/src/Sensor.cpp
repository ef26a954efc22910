#include "online/Sensor.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "Random.h"

namespace ompl_aatsipp::online
{
    void SensorOptions::validate() const
    {
        if (!(rate > 0.0 && std::isfinite(rate)))
            throw std::invalid_argument("SensorOptions.rate must be finite and > 0 Hz, got " + std::to_string(rate));
        if (!(noise >= 0.0 && std::isfinite(noise)))
            throw std::invalid_argument("SensorOptions.noise must be finite and >= 0 m, got " + std::to_string(noise));
    }

    Sensor::Sensor(const World &world, const SensorOptions &options)
      : world_(world), options_(options), state_(detail::deriveSeed(options.seed, 2))
    {
        options_.validate();
    }

    std::vector<Observation> Sensor::observe(double t)
    {
        std::vector<Observation> out;
        out.reserve(world_.numObstacles());
        detail::Random rng(state_);
        for (std::size_t i = 0; i < world_.numObstacles(); ++i)
        {
            Observation o;
            o.t = t;
            o.obstacle = i;
            o.position = world_.obstaclePosition(i, t);
            if (options_.noise > 0.0)
            {
                double dx = 0.0, dy = 0.0;
                rng.inDisk(options_.noise, dx, dy);
                o.position.x += dx;
                o.position.y += dy;
            }
            out.push_back(o);
        }
        state_ = rng.next();
        return out;
    }
}
