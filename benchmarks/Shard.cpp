#include "Shard.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "ompl_aatsipp/io/WriteFile.h"

namespace ompl_aatsipp::bench
{
    namespace
    {
        bool parseCount(const std::string &s, std::size_t &out)
        {
            if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
                return false;
            out = std::stoul(s);
            return true;
        }

        std::vector<std::string> splitTabs(const std::string &line)
        {
            std::vector<std::string> fields;
            std::size_t begin = 0;
            for (std::size_t tab; (tab = line.find('\t', begin)) != std::string::npos; begin = tab + 1)
                fields.push_back(line.substr(begin, tab - begin));
            fields.push_back(line.substr(begin));
            return fields;
        }

        const std::string kMagic = "# ompl_aatsipp shard records";
    }

    std::string Shard::text() const { return std::to_string(index) + "/" + std::to_string(count); }

    Shard parseShard(const std::string &text)
    {
        const std::size_t slash = text.find('/');
        Shard s;
        if (slash == std::string::npos || !parseCount(text.substr(0, slash), s.index) || !parseCount(text.substr(slash + 1), s.count))
            throw std::invalid_argument("--shard: '" + text + "' is not I/N (two whole numbers, shard I of N, 0 <= I < N)");
        if (s.count == 0)
            throw std::invalid_argument("--shard: '" + text + "': N must be at least 1");
        if (s.index >= s.count)
            throw std::invalid_argument("--shard: '" + text + "': I must be below N (shards are numbered 0 to N-1)");
        return s;
    }

    void writeShardRecords(const std::string &dir, const std::string &runner, const Shard &shard, const std::string &gridKey,
                           const std::string &records)
    {
        std::filesystem::create_directories(dir);
        const std::string header = kMagic + "\nrunner\t" + runner + "\nshard\t" + shard.text() + "\ngrid\t" + escapeField(gridKey) + "\n";
        io::writeFileAtomically((std::filesystem::path(dir) / kShardRecords).string(), header + records);
    }

    std::vector<ShardRecord> readShardRecords(const std::vector<std::string> &dirs, const std::string &runner,
                                              const std::string &gridKey)
    {
        if (dirs.empty())
            throw std::invalid_argument("--merge: no shard folders given");
        std::map<std::size_t, std::vector<ShardRecord>> byIndex;
        std::size_t count = 0;
        for (const std::string &dir : dirs)
        {
            const std::string path = (std::filesystem::path(dir) / kShardRecords).string();
            std::ifstream in(path);
            if (!in)
                throw std::invalid_argument(path + ": cannot read (is " + dir + " the --output of a run with --shard?)");
            std::string line;
            std::vector<std::string> head;
            for (int k = 0; k < 4 && std::getline(in, line); ++k)
                head.push_back(line);
            if (head.size() < 4 || head[0] != kMagic)
                throw std::invalid_argument(path + ": not a shard record file (its header is missing)");
            const std::vector<std::string> who = splitTabs(head[1]), which = splitTabs(head[2]), grid = splitTabs(head[3]);
            if (who.size() != 2 || who[0] != "runner" || who[1] != runner)
                throw std::invalid_argument(path + ": written by " + (who.size() == 2 ? who[1] : "an unknown runner") + ", not " + runner);
            if (which.size() != 2 || which[0] != "shard")
                throw std::invalid_argument(path + ": no 'shard I/N' line");
            const Shard s = parseShard(which[1]);
            if (grid.size() != 2 || grid[0] != "grid" || unescapeField(grid[1]) != gridKey)
                throw std::invalid_argument(path + ": shard of another experiment (its options are '" +
                                            (grid.size() == 2 ? unescapeField(grid[1]) : std::string()) + "', the merge's are '" + gridKey +
                                            "'; give --merge the shards' own options)");
            if (count != 0 && s.count != count)
                throw std::invalid_argument(path + ": shard " + s.text() + " of " + std::to_string(s.count) + ", the others are of " +
                                            std::to_string(count));
            count = s.count;
            if (byIndex.count(s.index))
                throw std::invalid_argument(path + ": shard " + s.text() + " given twice");
            std::vector<ShardRecord> &records = byIndex[s.index];
            for (std::size_t number = 5; std::getline(in, line); ++number)
                if (!line.empty())
                    records.push_back({splitTabs(line), path + ":" + std::to_string(number), dir});
        }
        if (byIndex.size() != count)
        {
            std::string missing;
            for (std::size_t k = 0; k < count; ++k)
                if (!byIndex.count(k))
                    missing += (missing.empty() ? "" : ", ") + std::to_string(k);
            throw std::invalid_argument("--merge: shards " + missing + " of " + std::to_string(count) + " are missing");
        }
        std::vector<ShardRecord> all;
        for (auto &[index, records] : byIndex)
            all.insert(all.end(), records.begin(), records.end());
        return all;
    }

    std::string exact(double v)
    {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        return buf;
    }

    void requireFields(const ShardRecord &r, std::size_t n)
    {
        if (r.fields.size() != n)
            throw std::invalid_argument(r.where + ": " + std::to_string(r.fields.size()) + " fields, expected " + std::to_string(n) +
                                        " for '" + r.fields[0] + "'");
    }

    double toDouble(const ShardRecord &r, std::size_t field)
    {
        const std::string &s = r.fields.at(field);
        char *end = nullptr;
        errno = 0;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0' || errno == ERANGE)
            throw std::invalid_argument(r.where + ": field " + std::to_string(field + 1) + " '" + s + "' is not a number");
        return v;
    }

    std::size_t toSize(const ShardRecord &r, std::size_t field)
    {
        const std::string &s = r.fields.at(field);
        if (s.empty() || s.size() > 18 || s.find_first_not_of("0123456789") != std::string::npos)
            throw std::invalid_argument(r.where + ": field " + std::to_string(field + 1) + " '" + s + "' is not a whole number");
        return std::stoull(s);
    }

    std::string escapeField(const std::string &text)
    {
        std::string out;
        for (char c : text)
            out += c == '\\' ? "\\\\" : c == '\t' ? "\\t" : c == '\n' ? "\\n" : std::string(1, c);
        return out;
    }

    std::string unescapeField(const std::string &text)
    {
        std::string out;
        for (std::size_t k = 0; k < text.size(); ++k)
        {
            if (text[k] == '\\' && k + 1 < text.size())
            {
                const char c = text[++k];
                out += c == 't' ? '\t' : c == 'n' ? '\n' : c;
            }
            else
                out += text[k];
        }
        return out;
    }
}
