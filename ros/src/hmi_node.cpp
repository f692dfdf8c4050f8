// hmi: the driver's side in RViz. Every free parking space is a clickable
// interactive marker (RViz's Interact tool): a click selects it (/select_space).
// The mode (MANUAL or AUTO) is switched on /hmi/set_mode and published on
// /hmi/mode (latched; the stack starts in its mode, and MANUAL -> AUTO is the
// driver's handover); the mode, the planner's and controller's status and the
// last event are shown as text.
// In:  /hmi/set_mode (std_msgs/String), /planner/status, /controller/status, /stack/events, /sim/events
// Out: /select_space, /hmi/mode, /hmi/text (visualization_msgs/Marker), /hmi/update (interactive markers)
// Parameters: ~lot (a parking-lot file), ~mode (initial: AUTO).

#include <memory>

#include <interactive_markers/interactive_marker_server.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include "autodrive/core/error.hpp"
#include "autodrive/map/parking_lot.hpp"

#include "conversions.hpp"
#include "node.hpp"

namespace {

using namespace autodrive;

class HmiNode {
 public:
  HmiNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : lot_(map::load_parking_lot(ros_bridge::required_string(pnh, "lot"))),
        server_(std::make_unique<interactive_markers::InteractiveMarkerServer>("hmi")) {
    pnh.param<std::string>("mode", mode_, "AUTO");
    if (mode_ != "AUTO" && mode_ != "MANUAL")
      throw Error(pnh.resolveName("mode"), "expected AUTO or MANUAL, got '" + mode_ + "'");
    select_pub_ = nh.advertise<std_msgs::String>("select_space", 1);
    mode_pub_ = nh.advertise<std_msgs::String>("hmi/mode", 1, true);
    text_pub_ = nh.advertise<visualization_msgs::Marker>("hmi/text", 1, true);
    subs_.push_back(nh.subscribe("hmi/set_mode", 5, &HmiNode::on_set_mode, this, ros::TransportHints().tcpNoDelay()));
    subs_.push_back(
        nh.subscribe<std_msgs::String>("planner/status", 5, [this](const auto& m) { show(planner_, m->data); }));
    subs_.push_back(
        nh.subscribe<std_msgs::String>("controller/status", 5, [this](const auto& m) { show(controller_, m->data); }));
    subs_.push_back(nh.subscribe<std_msgs::String>("sim/events", 5, [this](const auto& m) { show(event_, m->data); }));
    subs_.push_back(
        nh.subscribe<std_msgs::String>("stack/events", 5, [this](const auto& m) { show(event_, m->data); }));
    for (const map::ParkingSpace& s : lot_.spaces) {
      if (!s.occupied) add_space(s);
    }
    server_->applyChanges();
    publish_mode();
  }

 private:
  void add_space(const map::ParkingSpace& s) {
    visualization_msgs::InteractiveMarker im;
    im.header.frame_id = "map";
    im.name = s.id;
    im.description = "";
    im.pose = ros_bridge::to_msg(s.center);
    // Above the lot's markers (outlines and keep-out zones at 0.02 m), or
    // RViz picks those under the cursor instead of the button.
    im.pose.position.z = 0.1;
    im.scale = static_cast<float>(std::max(s.length_m, s.width_m));
    visualization_msgs::Marker box;
    box.type = visualization_msgs::Marker::CUBE;
    box.scale.x = 0.9 * s.length_m;
    box.scale.y = 0.9 * s.width_m;
    box.scale.z = 0.02;
    box.color.r = 0.1f, box.color.g = 0.8f, box.color.b = 0.2f, box.color.a = 0.25f;
    visualization_msgs::InteractiveMarkerControl button;
    button.interaction_mode = visualization_msgs::InteractiveMarkerControl::BUTTON;
    button.always_visible = true;
    button.name = "select";
    button.markers.push_back(box);
    im.controls.push_back(button);
    server_->insert(im, [this](const visualization_msgs::InteractiveMarkerFeedbackConstPtr& f) {
      if (f->event_type != visualization_msgs::InteractiveMarkerFeedback::BUTTON_CLICK) return;
      std_msgs::String m;
      m.data = f->marker_name;
      select_pub_.publish(m);
      show(event_, "selected " + f->marker_name);
    });
  }

  void on_set_mode(const std_msgs::String& m) {
    if (m.data != "AUTO" && m.data != "MANUAL") {
      ROS_ERROR("hmi: set_mode: expected AUTO or MANUAL, got '%s'", m.data.c_str());
      return;
    }
    mode_ = m.data;
    publish_mode();
  }

  void publish_mode() {
    std_msgs::String m;
    m.data = mode_;
    mode_pub_.publish(m);
    show(event_, "mode " + mode_);
  }

  void show(std::string& field, const std::string& text) {
    field = text;
    visualization_msgs::Marker t;
    t.header.frame_id = "map";
    t.header.stamp = ros::Time::now();
    t.ns = "hmi";
    t.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    t.pose.position.x = 32.5;
    t.pose.position.y = -1.0;  // below the lot, inside the RViz view
    t.pose.position.z = 1.0;
    t.pose.orientation.w = 1.0;
    t.scale.z = 1.4;
    t.color.r = 1.0f, t.color.g = 0.85f, t.color.b = 0.2f, t.color.a = 1.0f;
    t.text = mode_ + " | planner: " + planner_ + " | controller: " + controller_ + " | " + event_;
    text_pub_.publish(t);
  }

  map::ParkingLot lot_;
  std::unique_ptr<interactive_markers::InteractiveMarkerServer> server_;
  std::string mode_{"AUTO"}, planner_{"-"}, controller_{"-"}, event_{"-"};
  ros::Publisher select_pub_, mode_pub_, text_pub_;
  std::vector<ros::Subscriber> subs_;
};

}  // namespace

int main(int argc, char** argv) {
  return autodrive::ros_bridge::run_node(argc, argv, "hmi", [](ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    HmiNode node(nh, pnh);
    ros::spin();
  });
}
