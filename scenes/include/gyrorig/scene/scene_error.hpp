#pragma once
#include <stdexcept>
#include <string>

namespace gyrorig::scene {

// A scene that failed to load or validate. what() is one line:
// "FILE:LINE: KEY.PATH: what is wrong". The command maps it to exit status 2.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gyrorig::scene
