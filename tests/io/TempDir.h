#ifndef OMPL_AATSIPP_TESTS_IO_TEMP_DIR_H
#define OMPL_AATSIPP_TESTS_IO_TEMP_DIR_H

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "ompl_aatsipp/io/FormatError.h"

// A directory of its own per test, removed afterwards, so error messages can be checked against known paths.
class TempDir
{
public:
    TempDir()
    {
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = std::filesystem::temp_directory_path() /
               ("ompl_aatsipp_io_" + std::to_string(::getpid()) + "_" + (info ? info->name() : "x"));
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    ~TempDir() { std::filesystem::remove_all(dir_); }
    TempDir(const TempDir &) = delete;
    TempDir &operator=(const TempDir &) = delete;

    std::string path(const std::string &name) const { return (dir_ / name).string(); }

    std::string write(const std::string &name, const std::string &content) const
    {
        std::ofstream(path(name), std::ios::binary) << content;
        return path(name);
    }

private:
    std::filesystem::path dir_;
};

/** The message of the FormatError that f throws; fails the test when it throws nothing or something else. */
template <typename F>
std::string formatErrorOf(F &&f)
{
    try
    {
        f();
    }
    catch (const ompl_aatsipp::io::FormatError &e)
    {
        return e.what();
    }
    catch (const std::exception &e)
    {
        ADD_FAILURE() << "expected FormatError, got: " << e.what();
        return {};
    }
    ADD_FAILURE() << "expected FormatError, nothing was thrown";
    return {};
}

inline std::string dataPath(const std::string &relative) { return std::string(OMPL_AATSIPP_DATA_DIR) + "/" + relative; }

#endif
