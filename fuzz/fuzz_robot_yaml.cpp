// libFuzzer harness: a robot YAML file through load_robot. The YAML may name
// "../robots/pendulum_cart.urdf" (the seeds do): a valid URDF is placed there.
#include "fuzz_common.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace {
// A copy of tests/data/robots/pendulum_cart.urdf reduced to what the seeds' YAML refers to.
constexpr const char* kUrdf = R"(<?xml version="1.0"?>
<robot name="pendulum_cart">
  <link name="body">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.025"/></inertial>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.3 0.2 0.1"/></geometry></collision>
  </link>
  <link name="leg_a">
    <inertial><origin xyz="0 0 -0.1" rpy="0 0 0"/><mass value="0.2"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0001"/></inertial>
    <collision name="capsule"><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><cylinder radius="0.02" length="0.2"/></geometry></collision>
  </link>
  <link name="leg_b">
    <inertial><origin xyz="0 0 -0.1" rpy="0 0 0"/><mass value="0.2"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0001"/></inertial>
    <collision><origin xyz="0 0 -0.1" rpy="0 0 0"/><geometry><cylinder radius="0.02" length="0.2"/></geometry></collision>
  </link>
  <joint name="hinge_a" type="revolute">
    <parent link="body"/><child link="leg_a"/><origin xyz="0.12 0 -0.05" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" effort="5" velocity="10"/>
  </joint>
  <joint name="hinge_b" type="continuous">
    <parent link="body"/><child link="leg_b"/><origin xyz="-0.12 0 -0.05" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
</robot>
)";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace selfmodel;
  static const bool once = [] {
    std::filesystem::create_directories(fuzz::scratch() / "robots");
    std::filesystem::create_directories(fuzz::scratch() / "yaml");
    fuzz::write_file("robots/pendulum_cart.urdf", kUrdf);
    return true;
  }();
  (void)once;
  const auto path = fuzz::write_file("yaml/robot.yaml", fuzz::bytes(data, size));
  return fuzz::run_one([&] { load_robot(path.string()); });
}
