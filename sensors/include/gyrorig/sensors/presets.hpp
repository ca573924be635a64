#pragma once
// Datasheet presets for the parts on the paper's two boards (shared/datasheets.md), and the
// paper rig's potentiometer, op-amp stage, logger and static calibration. As-built values
// start equal to the nominal ones; a scene overrides them per axis. Values no source gives
// are marked "assumed" in presets.cpp, next to the value, with the reasoning.
#include <string>
#include <vector>

#include "gyrorig/sensors/suite_spec.hpp"

namespace gyrorig::sensors {

std::vector<std::string> gyro_preset_names();   // IDG-300, IDG-500
std::vector<std::string> accel_preset_names();  // ADXL330, ADXL335

// IDG-300: outputs x, y. IDG-500: x, y (logged by default) and x45, y45 (the 4.5x outputs,
// not logged by default). Throws core::InputError naming the part if it is unknown.
GyroSpec gyro_preset(const std::string& part, double supply_V);
// Ratiometric: sensitivity and zero-g scale with the board's supply.
AccelSpec accel_preset(const std::string& part, double supply_V);

// The parts a board name implies when a scene does not say: a name starting "idg500" carries
// the IDG-500 and ADXL335, any other the IDG-300 and ADXL330 (SparkFun's two IMU-5DOF boards).
std::string default_gyro_part(const std::string& board_name);
std::string default_accel_part(const std::string& board_name);

PotentiometerSpec paper_potentiometer();
OpAmpSpec paper_opamp();
LoggerSpec paper_logger();
PotStaticSpec paper_pot_static();
double paper_board_supply_V();

// The paper's suite for a board name: presets as above, nominal = as-built.
SuiteSpec paper_suite(const std::string& board_name = "idg300");

}  // namespace gyrorig::sensors
