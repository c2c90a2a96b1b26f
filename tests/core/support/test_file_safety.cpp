// The file-safety units: the one opening path (core/support/file_read.hpp), file identity, the
// interrupt clean-up of atomic writes (core/support/atomic_file.hpp) and printable_field
// (core/support/utf8.hpp).
#include "core/support/atomic_file.hpp"
#include "core/support/file_read.hpp"
#include "core/support/utf8.hpp"
#include "tests/support/child_with_deadline.hpp"
#include "tests/support/result_test_support.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/text_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using phonglab::testing::write_text;
using namespace phonglab;
using phonglab::testing::error_message;

namespace {

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> names_in(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

class FileSafety : public ::testing::Test {
protected:
    void SetUp() override {
        const auto made =
            phonglab::testing::make_temp_dir(fs::temp_directory_path(), "phonglab-file-safety");
        ASSERT_TRUE(made.ok()) << made.error().message;
        dir_ = *made;
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    fs::path dir_;
};

}  // namespace

TEST_F(FileSafety, AFifoIsRefusedAtOnceWithoutWaitingForAWriter) {
    const fs::path fifo = dir_ / "preset.json";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
    const auto outcome = testing_child::run([&] { return error_message(read_regular_file(fifo, 1 << 20, "presets")); },
                                            std::chrono::seconds(5));
    ASSERT_TRUE(outcome.finished) << outcome.text;
    EXPECT_EQ(outcome.text, "is a FIFO (named pipe), not a regular file");
}

TEST_F(FileSafety, DevicesAndFoldersAreRefusedBeforeAnythingIsRead) {
    const auto zero = testing_child::run([] { return error_message(read_regular_file("/dev/zero", 1 << 20, "presets")); },
                                         std::chrono::seconds(5));
    ASSERT_TRUE(zero.finished) << zero.text;
    EXPECT_EQ(zero.text, "is a character device, not a regular file");
    Result<std::string> folder = read_regular_file(dir_, 1 << 20, "presets");
    EXPECT_EQ(error_message(folder), "is a directory, not a regular file");
    Result<std::string> missing = read_regular_file(dir_ / "nope.json", 1 << 20, "presets");
    EXPECT_EQ(error_message(missing), "no such file");
    Result<std::string> under_a_file = read_regular_file(dir_ / "nope.json" / "x", 1 << 20, "presets");
    EXPECT_EQ(error_message(under_a_file), "no such file");
    write_text(dir_ / "plain", "x");
    Result<std::string> through_a_file = read_regular_file(dir_ / "plain" / "x", 1 << 20, "presets");
    EXPECT_EQ(error_message(through_a_file), "no such file (a part of the path is not a folder)");
    EXPECT_EQ(error_message(read_regular_file("", 10, "presets")), "no file name given");
}

TEST_F(FileSafety, TheSizeLimitIsCheckedByStatBeforeReading) {
    // A sparse file of 600 MiB: refused by its size, without reading (or allocating) any of it.
    const fs::path big = dir_ / "big.png";
    {
        const int fd = ::open(big.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        ASSERT_GE(fd, 0);
        ASSERT_EQ(::ftruncate(fd, off_t{600} << 20), 0);
        ::close(fd);
    }
    InputFile file = InputFile::open(big, std::uintmax_t{512} << 20, "textures");
    EXPECT_FALSE(file.is_open());
    EXPECT_EQ(file.error(), "the file is 629145600 bytes, over the 536870912-byte limit for textures");

    write_text(dir_ / "ten", "0123456789");
    const Result<std::string> ten = read_regular_file(dir_ / "ten", 10, "tests");
    ASSERT_TRUE(ten.ok()) << ten.error().message;
    EXPECT_EQ(*ten, "0123456789");
    EXPECT_EQ(error_message(read_regular_file(dir_ / "ten", 9, "tests")),
              "the file is 10 bytes, over the 9-byte limit for tests");
}

TEST_F(FileSafety, AReadStopsPastTheLimitWhenTheFileGrowsAfterItWasOpened) {
    write_text(dir_ / "growing", "abc");
    InputFile file = InputFile::open(dir_ / "growing", 5, "tests");
    ASSERT_TRUE(file.is_open()) << file.error();
    {
        std::ofstream more(dir_ / "growing", std::ios::app);
        more << "defghij";
    }
    EXPECT_FALSE(file.read_all());
    EXPECT_NE(file.error().find("over the 5-byte limit for tests (and growing)"), std::string::npos) << file.error();
}

TEST_F(FileSafety, SameFileSeesThroughLinksAndSpellings) {
    write_text(dir_ / "a.json", "{}");
    write_text(dir_ / "b.json", "{}");
    fs::create_symlink(dir_ / "a.json", dir_ / "link.json");
    fs::create_hard_link(dir_ / "a.json", dir_ / "hard.json");
    EXPECT_TRUE(same_file(dir_ / "a.json", dir_ / "link.json"));
    EXPECT_TRUE(same_file(dir_ / "a.json", dir_ / "hard.json"));
    EXPECT_TRUE(same_file(dir_ / "a.json", dir_ / "." / "a.json"));
    EXPECT_TRUE(same_file(dir_ / "a.json", dir_ / ".." / dir_.filename() / "a.json"));
    EXPECT_FALSE(same_file(dir_ / "a.json", dir_ / "b.json"));
    EXPECT_FALSE(same_file(dir_ / "a.json", dir_ / "missing.json"));

    const fs::path inputs[] = {dir_ / "b.json", dir_ / "a.json"};
    EXPECT_EQ(replaced_input(dir_ / "link.json", inputs).value_or(""), dir_ / "a.json");
    EXPECT_FALSE(replaced_input(dir_ / "new.json", inputs));
}

// The interrupt clean-up: a write interrupted between writing its temporary file and renaming
// it leaves the old file byte-identical and no temporary file, and the process still ends by
// the signal. Each case runs in a child process (the signal ends it).
namespace {

struct Interrupted {
    bool signalled = false;
    int signal = 0;
    int exit_code = -1;
};

Interrupted write_and_raise(const fs::path& target, int signal_number, bool ignore_first) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        if (ignore_first) std::signal(signal_number, SIG_IGN);
        set_write_fault_hook([signal_number](WriteStep step) {
            if (step == WriteStep::Rename) std::raise(signal_number);
            return 0;
        });
        const auto written = write_file_atomically(target, "the new text\n");
        ::_exit(written.ok() ? 0 : 3);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    Interrupted result;
    result.signalled = WIFSIGNALED(status);
    if (result.signalled) result.signal = WTERMSIG(status);
    if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    return result;
}

}  // namespace

TEST_F(FileSafety, AnInterruptedWriteLeavesNoTemporaryFileAndTheOldFileIntact) {
    for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
        SCOPED_TRACE(strsignal(signal_number));
        write_text(dir_ / "gold.json", "the old text\n");
        const Interrupted r = write_and_raise(dir_ / "gold.json", signal_number, false);
        EXPECT_TRUE(r.signalled) << "exit " << r.exit_code;
        EXPECT_EQ(r.signal, signal_number);
        EXPECT_EQ(names_in(dir_), std::vector<std::string>{"gold.json"});
        EXPECT_EQ(read_text(dir_ / "gold.json"), "the old text\n");
    }
}

TEST_F(FileSafety, AnIgnoredSignalStaysIgnoredAndTheWriteCompletes) {
    // As under nohup: SIGHUP ignored before the first write.
    write_text(dir_ / "gold.json", "the old text\n");
    const Interrupted r = write_and_raise(dir_ / "gold.json", SIGHUP, true);
    EXPECT_FALSE(r.signalled);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(names_in(dir_), std::vector<std::string>{"gold.json"});
    EXPECT_EQ(read_text(dir_ / "gold.json"), "the new text\n");
}

// Replace::Never: the write creates the target or leaves what is there. Each case runs through
// both ways of publishing: renameat2(RENAME_NOREPLACE) and the link(2) fallback.
class NoReplaceWrite : public FileSafety, public ::testing::WithParamInterface<bool> {
protected:
    void SetUp() override {
        FileSafety::SetUp();
        set_no_replace_link_fallback(GetParam());
    }
    void TearDown() override {
        set_no_replace_link_fallback(false);
        set_write_fault_hook({});
        FileSafety::TearDown();
    }
};

TEST_P(NoReplaceWrite, CreatesAFileThatIsNotThere) {
    EXPECT_TRUE(write_file_atomically(dir_ / "gold.json", "new\n", Replace::Never).ok());
    EXPECT_EQ(read_text(dir_ / "gold.json"), "new\n");
    EXPECT_EQ(names_in(dir_), std::vector<std::string>{"gold.json"}) << "a temporary file was left";
    EXPECT_EQ(fs::hard_link_count(dir_ / "gold.json"), 1u);
}

TEST_P(NoReplaceWrite, LeavesAnExistingFileAndSaysItExists) {
    write_text(dir_ / "gold.json", "old\n");
    const auto written = write_file_atomically(dir_ / "gold.json", "new\n", Replace::Never);
    ASSERT_FALSE(written.ok());
    EXPECT_TRUE(written.error().exists);
    EXPECT_EQ(written.error().describe(), "exists; not replaced (the existing file is unchanged)");
    EXPECT_EQ(read_text(dir_ / "gold.json"), "old\n");
    EXPECT_EQ(names_in(dir_), std::vector<std::string>{"gold.json"});
}

TEST_P(NoReplaceWrite, LeavesADanglingLinkOrAFolder) {
    fs::create_symlink("nowhere", dir_ / "a.json");
    fs::create_directory(dir_ / "b.json");
    for (const char* name : {"a.json", "b.json"}) {
        const auto written = write_file_atomically(dir_ / name, "new\n", Replace::Never);
        ASSERT_FALSE(written.ok()) << name;
        EXPECT_TRUE(written.error().exists) << name;
    }
    EXPECT_TRUE(fs::is_symlink(dir_ / "a.json"));
    EXPECT_FALSE(fs::exists(dir_ / "nowhere"));
    EXPECT_TRUE(fs::is_empty(dir_ / "b.json"));
    EXPECT_EQ(names_in(dir_), (std::vector<std::string>{"a.json", "b.json"}));
}

// Another process creates the target after the writer looked and before it publishes (the
// fault hook is called just before the last step).
TEST_P(NoReplaceWrite, LeavesAFileCreatedJustBeforeTheLastStep) {
    set_write_fault_hook([&](WriteStep step) {
        if (step == WriteStep::Rename) write_text(dir_ / "gold.json", "the racer's\n");
        return 0;
    });
    const auto written = write_file_atomically(dir_ / "gold.json", "new\n", Replace::Never);
    ASSERT_FALSE(written.ok());
    EXPECT_TRUE(written.error().exists);
    EXPECT_EQ(written.error().describe(), "exists; not replaced (the existing file is unchanged)");
    EXPECT_EQ(read_text(dir_ / "gold.json"), "the racer's\n");
    EXPECT_EQ(names_in(dir_), std::vector<std::string>{"gold.json"}) << "a temporary file was left";
}

TEST_P(NoReplaceWrite, AFailedLastStepIsNotExists) {
    set_write_fault_hook([](WriteStep step) { return step == WriteStep::Rename ? EXDEV : 0; });
    const auto written = write_file_atomically(dir_ / "gold.json", "new\n", Replace::Never);
    ASSERT_FALSE(written.ok());
    EXPECT_FALSE(written.error().exists);
    EXPECT_EQ(written.error().describe(),
              "cannot move the temporary file into place: Invalid cross-device link (nothing was written)");
    EXPECT_TRUE(names_in(dir_).empty());
}

INSTANTIATE_TEST_SUITE_P(Publish, NoReplaceWrite, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& p) {
                             return p.param ? "LinkFallback" : "RenameNoReplace";
                         });

// Replace::Allowed (every writer but import's) still replaces, the racer's file too.
TEST_F(FileSafety, TheDefaultModeReplacesAFileCreatedJustBeforeTheLastStep) {
    set_write_fault_hook([&](WriteStep step) {
        if (step == WriteStep::Rename) write_text(dir_ / "gold.json", "the racer's\n");
        return 0;
    });
    const auto written = write_file_atomically(dir_ / "gold.json", "new\n");
    set_write_fault_hook({});
    EXPECT_TRUE(written.ok());
    EXPECT_EQ(read_text(dir_ / "gold.json"), "new\n");
}

TEST(AtomicTempNames, AreRecognisedSoThatListingsSkipThem) {
    EXPECT_TRUE(is_atomic_temp_name(".gold.json.tmp-123-0"));
    EXPECT_TRUE(is_atomic_temp_name(".shot.png.tmp-99999-12"));
    EXPECT_FALSE(is_atomic_temp_name("gold.json"));
    EXPECT_FALSE(is_atomic_temp_name(".gold.json"));
    EXPECT_FALSE(is_atomic_temp_name("gold.json.tmp-123-0"));
    EXPECT_FALSE(is_atomic_temp_name(".gold.json.tmp-12a-0"));
    EXPECT_FALSE(is_atomic_temp_name(".gold.json.tmp-123-"));
    EXPECT_FALSE(is_atomic_temp_name(".tmp-1-2"));
}

TEST(PrintableField, EscapesControlBytesAndInvalidUtf8AndCutsLongFields) {
    EXPECT_EQ(printable_field("gold"), "gold");
    EXPECT_EQ(printable_field("caf\xC3\xA9 \xE6\x97\xA5"), "caf\xC3\xA9 \xE6\x97\xA5");  // kept as is
    EXPECT_EQ(printable_field("\x1b]0;pwned\x07"), "\\x1b]0;pwned\\x07");
    EXPECT_EQ(printable_field("a\nb\tc\x7f"), "a\\x0ab\\x09c\\x7f");
    EXPECT_EQ(printable_field("Latin-1 \xE9t\xE9"), "Latin-1 \\xe9t\\xe9");
    EXPECT_EQ(printable_field("\xC0\xAF"), "\\xc0\\xaf");            // overlong
    EXPECT_EQ(printable_field("\xED\xA0\x80"), "\\xed\\xa0\\x80");    // a surrogate
    EXPECT_EQ(printable_field(std::string("a\0b", 3)), "a\\x00b");
    const std::string huge(10'000'000, 'k');
    const std::string cut = printable_field(huge, 60);
    EXPECT_EQ(cut, std::string(60, 'k') + "... (10000000 bytes)");
    // Cut between characters, never inside one.
    EXPECT_EQ(printable_field("ab\xC3\xA9", 3), "ab... (4 bytes)");
}
