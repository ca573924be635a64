#pragma once
// PLACEHOLDER: the renders issue replaces this with the camera, light and marker parameters.
namespace gyrorig::renders {
struct CameraSpec {};
}  // namespace gyrorig::renders
