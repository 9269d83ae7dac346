#pragma once
// The names the library's InputErrors give the inputs they are about (InputError::source()), so
// that a front end names each its own way: the CLI by its flags (--method, --light, ...). A method
// option that cannot be used as given is an OptionError instead, carrying its MethodOption.
namespace sombra::gpu::input {

inline constexpr const char* kMethod = "method";    // a method's name (findMethod)
inline constexpr const char* kLight = "light";      // a frame's lights (FrameView::lights)
inline constexpr const char* kCamera = "camera";    // a view's camera, where no near plane can show it
inline constexpr const char* kTiming = "timing";    // parseTiming()'s spelling
inline constexpr const char* kDevice = "device";    // DeviceOptions::deviceName
inline constexpr const char* kDisabledFeature = "disabled feature";  // DeviceOptions::disabledFeatures

}  // namespace sombra::gpu::input
