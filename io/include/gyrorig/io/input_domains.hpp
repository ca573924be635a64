#pragma once
// The domain of every number calibrate reads, one entry for its option, its mapping-file key
// and its recording.json key, so that the three are refused alike (issue 9: a negative
// tolerance flipped the verdict, a NaN delay range was searched, a sample rate of 0 was kept).
// Each bound carries its reason; a value outside is refused with exit status 2 naming where it
// came from (the option, or the file and key).
#include <string>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/fields.hpp"

namespace gyrorig::io {

struct Domain {
  core::Range range;
  bool non_zero = false;  // 0 is outside too (a scale factor, a slope)
  bool whole = false;     // a whole number (bits, a sample count, a sign)
  const char* why = "";   // the reason for the bounds, appended to the message
};

namespace domain {
using core::Range;
// A logger's rate: a MEMS gyro's output bandwidth is at most a few kHz, and the ZPLP's length
// grows with the rate (100 kHz already needs 10^5 taps for the default 4 Hz transition).
inline const Domain kSampleRateHz{Range::above(0.0, 1e5), false, false,
                                  "a logger of MEMS gyros samples at most 100 kHz"};
inline const Domain kAdcBits{Range::between(1, 32), false, true, "an ADC has 1 to 32 bits"};
// The ADC's reference, its step and any voltage a logger reads: no logger input spans more
// than ±100 V.
inline const Domain kVrefV{Range::above(0.0, 100.0), false, false,
                           "a logger's ADC reference is at most 100 V"};
inline const Domain kLsbV{Range::above(0.0, 100.0), false, false,
                          "the ADC step is positive and at most the 100 V a logger spans"};
inline const Domain kLoggerVoltageV{Range::between(-100.0, 100.0), false, false,
                                    "no logger input spans more than ±100 V"};
inline const Domain kPotStdV{Range::between(0.0, 100.0), false, false,
                             "a standard deviation is not negative"};
// Times on the recording's clock; where they must lie within the recording is checked once
// it is read.
// A logger's tick, for a time column counted in ticks (1 ns to 1 min).
inline const Domain kTickS{Range::between(1e-9, 60.0), false, false,
                           "a logger's tick, between 1 ns and a minute"};
// A column by position, #1 to #9999 (a line holds at most core::kMaxLineBytes).
inline const Domain kColumnPosition{Range::between(1, 9999), false, true,
                                    "a column's 1-based position in its line"};
inline const Domain kTimeS{Range::between(-1e9, 1e9), false, false, "a time on the logger's clock"};
inline const Domain kDurationS{Range::between(0.0, 1e9), false, false, "a duration"};
inline const Domain kCornerHz{Range::between(0.0, 1e5), false, false,
                              "a filter corner, 0 for none, below the highest sample rate"};
inline const Domain kAngleDeg{Range::between(-360.0, 360.0), false, false,
                              "a protractor angle within a turn either way"};
inline const Domain kTrial{Range::between(1, 1e6), false, true, "trials are numbered 1, 2, ..."};
inline const Domain kSamples{Range::between(3, 1e12), false, true, "calibrate needs 3 rows"};
// accel_six_position.csv: a face's nominal gravity along a board axis, and its samples.
inline const Domain kUnitG{Range::between(-1, 1), false, true,
                           "-1, 0 or 1 g along each board axis"};
inline const Domain kFaceSamples{Range::between(1, 1e9), false, true,
                                 "a face is logged for at least one sample"};
inline const Domain kPivotAxisSign{Range::between(-1, 1), true, true,
                                   "+1 or -1: along or against the pivot axis"};
// Datasheet values, with the scene's own ranges (scenes/README.md, sensors.board.gyro).
inline const Domain kNominalScaleVPerDps{Range::between(-10.0, 10.0), true, false,
                                         "a gyro's sensitivity is non-zero, within ±10 V/(°/s)"};
inline const Domain kScaleTolerancePct{Range::above(0.0, 100.0), false, false,
                                       "a tolerance band is positive and at most ±100 %"};
inline const Domain kNominalZeroRateV{Range::between(-10.0, 10.0), false, false,
                                      "a gyro's output lies within ±10 V"};
inline const Domain kGyroLsbDps{Range::above(0.0, 100.0), false, false,
                                "a digital gyro's output step is positive and at most 100 °/s"};
inline const Domain kFullScaleDps{Range::above(0.0, 1e5), false, false,
                                  "no MEMS gyro's range reaches 10^5 °/s"};
// The encoder's channel (sensors.encoder: 1 to 100000 lines, x4).
inline const Domain kCountsPerRev{Range::between(4, 800000), false, true,
                                  "x4 counts of an encoder of 1 to 100000 lines, 1 or 2 heads"};
inline const Domain kReadHeads{Range::between(1, 2), false, true,
                               "one read head, or two diametrically opposite"};
inline const Domain kLinesPerRev{Range::between(1, 100000), false, true,
                                 "an encoder disc of 1 to 100000 lines"};
inline const Domain kEccentricityArcsec{
    Range::between(0.0, 36000.0), false, false,
    "an encoder's once-per-turn error is arcseconds to arcminutes, under 10 degrees"};
inline const Domain kCountFrequencyHz{Range::above(0.0, 1e9), false, false,
                                      "an encoder module follows up to a few MHz of lines"};
// The potentiometer line given instead of pot_static.csv.
inline const Domain kPotSlopeVPerDeg{Range::between(-10.0, 10.0), true, false,
                                     "a pot slope is non-zero and under 10 V per degree"};
// The method (calib::CalibrationOptions). The filter's edges must also lie below half the
// sample rate and in order, which calib checks against the recording.
inline const Domain kFilterEdgeHz{Range::above(0.0, 5e4), false, false,
                                  "an edge lies above 0 and below half the highest sample rate"};
inline const Domain kAttenuationDb{
    Range::above(0.0, 300.0), false, false,
    "an attenuation is positive; double precision resolves at most about 300 dB"};
inline const Domain kMinRateDps{Range::above(0.0, 1e4), false, false,
                                "a threshold above 0 and within a MEMS gyro's range"};
inline const Domain kMaxDelayS{Range::above(0.0, 1.0), false, false,
                               "a gyro's filters delay it by milliseconds, never a second"};
inline const Domain kClockTolerancePpm{Range::between(0.0, 1e5), false, false,
                                       "a logger's clock is within 0 to 10 % of its rate"};
}  // namespace domain

// Empty when v lies in d; otherwise what is wrong and why ("value -10 is out of range: must
// be greater than 0 and at most 100 (a tolerance band is ...)").
std::string domain_problem(double v, const Domain& d);

// v, or InputError at `where` when it lies outside d.
double checked(double v, const Domain& d, const core::Where& where);

}  // namespace gyrorig::io
