// A thread's IpoptApplication is released under the lock around MUMPS
// (model/ipopt_application.h). Two study threads that ended together once released theirs
// at once, and MUMPS freed its workspace twice (ASan, in CI).
#include <gtest/gtest.h>

#include <IpIpoptApplication.hpp>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "model/ipopt_application.h"

namespace ankle {
namespace {

// Thread-local objects are destroyed in the reverse order of their construction: one made
// before the application says when the application's release has returned.
struct SaysWhenDestroyed {
    std::atomic<bool>* destroyed = nullptr;
    ~SaysWhenDestroyed() {
        if (destroyed) *destroyed = true;
    }
};

TEST(ThreadIpoptApplication, IsReleasedOnlyWhenTheLockIsFree) {
    std::atomic<bool> made{false};
    std::atomic<bool> released{false};
    std::unique_lock<std::mutex> lock(ipoptLinearSolverMutex());
    std::thread t([&] {
        thread_local SaysWhenDestroyed witness;
        witness.destroyed = &released;
        thread_local ThreadIpoptApplication held;
        held.app = IpoptApplicationFactory();
        made = true;
    });
    while (!made) std::this_thread::yield();
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    EXPECT_FALSE(released) << "the application was released while another thread held the lock";
    lock.unlock();
    t.join();
    EXPECT_TRUE(released);
}

TEST(ThreadIpoptApplication, AThreadThatNeverMadeOneDoesNotWait) {
    std::atomic<bool> released{false};
    const std::lock_guard<std::mutex> lock(ipoptLinearSolverMutex());
    std::thread t([&] {
        thread_local SaysWhenDestroyed witness;
        witness.destroyed = &released;
    });
    t.join();  // would deadlock if every thread took the lock at its end
    EXPECT_TRUE(released);
}

}  // namespace
}  // namespace ankle
