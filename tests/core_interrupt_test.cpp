// Ctrl-C as a request: the handler raises the flag and the work unwinds at its next check.
#include "gyrorig/core/interrupt.hpp"

#include <gtest/gtest.h>

#include <csignal>

namespace gyrorig::core {
namespace {

TEST(Interrupt, ASignalRaisesTheFlagInsteadOfEndingTheProcess) {
  clear_interrupt();
  install_interrupt_handlers();
  EXPECT_FALSE(interrupt_requested());
  EXPECT_NO_THROW(throw_if_interrupted());
  std::raise(SIGTERM);  // with the default action this would end the test binary
  EXPECT_TRUE(interrupt_requested());
  EXPECT_EQ(interrupt_signal(), SIGTERM);
  EXPECT_THROW(throw_if_interrupted(), Interrupted);
  clear_interrupt();
  EXPECT_FALSE(interrupt_requested());
  EXPECT_EQ(interrupt_signal(), 0);
  request_interrupt();
  EXPECT_THROW(throw_if_interrupted(), Interrupted);
  clear_interrupt();
  // The handler resets itself after one signal: leave the default in place for other tests.
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace
}  // namespace gyrorig::core
