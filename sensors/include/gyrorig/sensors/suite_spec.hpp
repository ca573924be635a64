#pragma once
// PLACEHOLDER: the sensors issue replaces this with the full parameter structs. The one field
// the app already relies on is logger.sample_rate_Hz.
namespace gyrorig::sensors {
struct LoggerSpec {
  double sample_rate_Hz = 200.0;
};
struct SuiteSpec {
  LoggerSpec logger;
};
}  // namespace gyrorig::sensors
