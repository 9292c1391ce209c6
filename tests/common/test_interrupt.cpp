// SIGINT/SIGTERM are recorded, not acted on, and become an Interrupted exception where the
// program checks (interrupt.h). Each test case runs in its own process under CTest.

#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "scratch_files.h"

#include "interrupt.h"

using namespace clearance;

TEST_CASE("interrupt: nothing is pending until a signal arrives") {
  InstallInterruptHandlers();
  CHECK(InterruptSignal() == 0);
  CHECK_NOTHROW(ThrowIfInterrupted());
}

TEST_CASE("interrupt: SIGTERM is recorded and thrown as exit status 143; the process lives on") {
  InstallInterruptHandlers();
  REQUIRE(raise(SIGTERM) == 0);
  CHECK(InterruptSignal() == SIGTERM);
  try {
    ThrowIfInterrupted();
    FAIL("no Interrupted thrown");
  } catch (const Interrupted& e) {
    CHECK(e.signal() == SIGTERM);
    CHECK(e.exit_status() == 143);
    CHECK_THAT(e.what(), Catch::Contains("signal 15"));
  }
  REQUIRE(raise(SIGINT) == 0);  // the first signal is the one reported
  CHECK(InterruptSignal() == SIGTERM);
}

TEST_CASE("interrupt: an abort removes the registered unfinished output and still dies of SIGABRT") {
  const std::filesystem::path dir = testing::ScratchDir("interrupt", "abort");
  const std::filesystem::path unfinished = dir / "out.tmp-abc123", forgotten = dir / "kept";
  std::filesystem::create_directories(unfinished / "sub");
  std::ofstream(unfinished / "sub" / "summary.json") << "{";
  std::filesystem::create_directories(forgotten);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {  // the child: what `clearance run` does, then libsumo's failed assertion
    RemoveOnAbort(unfinished.string());
    RemoveOnAbort(forgotten.string());
    ForgetOnAbort(forgotten.string());
    abort();
  }
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGABRT);
  CHECK_FALSE(std::filesystem::exists(unfinished));
  CHECK(std::filesystem::exists(forgotten));
}
