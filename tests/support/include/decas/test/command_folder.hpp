// command_folder.hpp -- the fixture of the tests that drive the built `decas` binary: a fresh
// folder per test (removed afterwards) and the names of the three run outputs in it.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "decas/test/command.hpp"

namespace decas::test {

class CommandFolder : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("decas-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name()) + "-" +
                std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::filesystem::path write(const std::string& name, const std::string& text) const {
        std::ofstream(dir_ / name) << text;
        return dir_ / name;
    }
    // " --steps DIR/STEM.steps --report DIR/STEM.json --plot DIR/STEM.svg"
    std::string outputs(const std::string& stem) const {
        return " --steps " + (dir_ / (stem + ".steps")).string() + " --report " + (dir_ / (stem + ".json")).string() +
               " --plot " + (dir_ / (stem + ".svg")).string();
    }
    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& entry : std::filesystem::directory_iterator(dir_)) names.push_back(entry.path().filename().string());
        return names;
    }
    bool empty() const { return std::filesystem::is_empty(dir_); }
    nlohmann::json report(const std::string& stem) const { return nlohmann::json::parse(slurp(dir_ / (stem + ".json"))); }
    std::filesystem::path dir_;
};

}  // namespace decas::test
