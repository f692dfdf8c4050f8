# rosdep keys of package.xml that neither Debian's rosdep database
# (/usr/share/python3-rosdep2/debian.yaml: the ROS packages) nor, on a machine
# without the network, rosdistro's base.yaml resolves: the system libraries of
# the core. Add to a rosdep sources list:
#   yaml file:///PATH/TO/autodrive/ros/rosdep.yaml
# (scripts/ros_test.sh checks with it that rosdep resolves every key.)
eigen:
  debian: [libeigen3-dev]
  ubuntu: [libeigen3-dev]
yaml-cpp:
  debian: [libyaml-cpp-dev]
  ubuntu: [libyaml-cpp-dev]
libfcl-dev:
  debian: [libfcl-dev]
  ubuntu: [libfcl-dev]
coinor-libipopt-dev:
  debian: [coinor-libipopt-dev]
  ubuntu: [coinor-libipopt-dev]
libstb-dev:
  debian: [libstb-dev]
  ubuntu: [libstb-dev]
gtest:
  debian: [libgtest-dev]
  ubuntu: [libgtest-dev]
