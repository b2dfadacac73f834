#include "dem/wall_motion_parameters.h"

#include <deal.II/base/utilities.h>

#include <string>

namespace torshear::dem::internal
{
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;
  using dealii::Patterns::List;
  using dealii::Patterns::Selection;

  namespace
  {
    const auto vector_pattern = List(Double(), 3, 3);

    constexpr KeywordTable<MotionGroup::Kind, 5> motion_kind_keywords{
      {{MotionGroup::Kind::fixed, "fixed"},
       {MotionGroup::Kind::velocity, "velocity"},
       {MotionGroup::Kind::rotation, "rotation"},
       {MotionGroup::Kind::rigid_body, "rigid_body"},
       {MotionGroup::Kind::tethered, "tethered"}}};
  } // namespace

  void declare_walls(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("walls");
    prm.declare_entry("number of planes", "0", Integer(0, max_planes),
                      "Number of 'plane k' subsections used [-]. Range "
                      "[0, 6].");
    for (unsigned int k = 0; k < max_planes; ++k)
      {
        prm.enter_subsection("plane " + std::to_string(k));
        prm.declare_entry("point", "0, 0, 0", vector_pattern,
                          "A point of the plane [m].");
        prm.declare_entry("normal", "0, 0, 1", vector_pattern,
                          "Normal pointing to the particles [-]; need not "
                          "be unit length, must not be zero.");
        prm.declare_entry("velocity", "0, 0, 0", vector_pattern,
                          "Constant velocity of the plane [m/s].");
        prm.declare_entry("material", "glass", dealii::Patterns::Anything(),
                          "Name of the plane's material [-].");
        prm.leave_subsection();
      }
    prm.declare_entry("number of cylinders", "0", Integer(0, max_cylinders),
                      "Number of 'cylinder k' subsections used [-]. Range "
                      "[0, 2].");
    for (unsigned int k = 0; k < max_cylinders; ++k)
      {
        prm.enter_subsection("cylinder " + std::to_string(k));
        prm.declare_entry("axis point", "0, 0", List(Double(), 2, 2),
                          "x, y of the vertical axis [m].");
        prm.declare_entry("radius", "0.025", Double(1.0e-6, 1.0e3),
                          "Inner radius [m]. Range [1e-6, 1e3].");
        prm.declare_entry("z min", "0", Double(),
                          "Lower end of the cylinder [m].");
        prm.declare_entry("z max", "0.15", Double(),
                          "Upper end of the cylinder [m]; above 'z min'.");
        prm.declare_entry("angular velocity", "0", Double(-1.0e4, 1.0e4),
                          "Spin about +z [rad/s]. Range [-1e4, 1e4].");
        prm.declare_entry("material", "glass", dealii::Patterns::Anything(),
                          "Name of the cylinder's material [-].");
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }

  void parse_walls(dealii::ParameterHandler &prm,
                   std::vector<DemParameters::PlaneSpec> &planes,
                   std::vector<DemParameters::CylinderSpec> &cylinders)
  {
    prm.enter_subsection("walls");
    planes.clear();
    const int n_planes = prm.get_integer("number of planes");
    for (int k = 0; k < n_planes; ++k)
      {
        prm.enter_subsection("plane " + std::to_string(k));
        DemParameters::PlaneSpec s;
        const auto point = vector3(prm.get("point"));
        const auto normal = vector3(prm.get("normal"));
        const auto velocity = vector3(prm.get("velocity"));
        s.wall.px = point[0];
        s.wall.py = point[1];
        s.wall.pz = point[2];
        s.wall.nx = normal[0];
        s.wall.ny = normal[1];
        s.wall.nz = normal[2];
        s.wall.vx = velocity[0];
        s.wall.vy = velocity[1];
        s.wall.vz = velocity[2];
        s.material = prm.get("material");
        planes.push_back(s);
        prm.leave_subsection();
      }
    cylinders.clear();
    const int n_cylinders = prm.get_integer("number of cylinders");
    for (int k = 0; k < n_cylinders; ++k)
      {
        prm.enter_subsection("cylinder " + std::to_string(k));
        DemParameters::CylinderSpec s;
        const auto axis =
          dealii::Utilities::split_string_list(prm.get("axis point"), ',');
        s.wall.cx = dealii::Utilities::string_to_double(axis[0]);
        s.wall.cy = dealii::Utilities::string_to_double(axis[1]);
        s.wall.radius = prm.get_double("radius");
        s.wall.z_min = prm.get_double("z min");
        s.wall.z_max = prm.get_double("z max");
        s.wall.angular_velocity = prm.get_double("angular velocity");
        s.material = prm.get("material");
        cylinders.push_back(s);
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }

  void declare_motion(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("motion");
    prm.declare_entry("number of groups", "0", Integer(0, max_motion_groups),
                      "Number of 'group k' subsections with prescribed "
                      "motion [-]. Range [0, 4].");
    for (unsigned int k = 0; k < max_motion_groups; ++k)
      {
        prm.enter_subsection("group " + std::to_string(k));
        prm.declare_entry("kind",
                          keyword_of(motion_kind_keywords, MotionGroup().kind),
                          Selection(selection_pattern(motion_kind_keywords)),
                          "Group motion [-]: fixed, velocity (constant), "
                          "rotation (about a vertical axis, theta = "
                          "amplitude sin(2 pi f t) + rate t), rigid_body "
                          "(one body: vertical translation and rotation "
                          "about the axis, free or prescribed, under an "
                          "axial load), tethered (integrated, spring to the "
                          "initial position plus an inward radial force).");
        prm.declare_entry("translation free", "true", Bool(),
                          "rigid_body: vertical translation free [-].");
        prm.declare_entry("rotation free", "false", Bool(),
                          "rigid_body: rotation about the axis free under "
                          "'applied torque'; else theta(t) as for "
                          "rotation [-].");
        prm.declare_entry("applied force", "0", Double(-1e9, 1e9),
                          "rigid_body: axial force on the body, negative "
                          "downwards [N].");
        prm.declare_entry("applied torque", "0", Double(-1e9, 1e9),
                          "rigid_body: torque about the axis [N m].");
        prm.declare_entry("body mass", "0", Double(0.0, 1e9),
                          "rigid_body: mass [kg]; 0: sum of the members.");
        prm.declare_entry("body inertia", "0", Double(0.0, 1e9),
                          "rigid_body: moment of inertia about the axis "
                          "[kg m^2]; 0: from the members.");
        prm.declare_entry("tether stiffness", "100", Double(0.0, 1e12),
                          "tethered: spring k of F = -k (x - x0) [N/m].");
        prm.declare_entry("radial force", "0", Double(0.0, 1e9),
                          "tethered: inward force on each member, e.g. "
                          "confining pressure x tributary area [N].");
        prm.declare_entry("tether damping", "0", Double(0.0, 1e9),
                          "tethered: drag c of F = -c v [N s/m]. Range "
                          "[0, 1e9].");
        prm.declare_entry("tether radial", "true", dealii::Patterns::Bool(),
                          "tethered: false keeps only the tangential and "
                          "vertical part of the spring [-].");
        prm.declare_entry("tether reference radius", "0", Double(0.0, 1e3),
                          "tethered: > 0 moves each member's reference "
                          "radially to this distance from the axis; 0: "
                          "the initial position [m]. Range [0, 1e3].");
        prm.declare_entry("id min", "0", Integer(0),
                          "Members: global ids in [id min, id max] [-].");
        prm.declare_entry("id max", "0", Integer(0), "See 'id min' [-].");
        prm.declare_entry("z min", "-1e9", Double(),
                          "Members must also lie at z >= z min at t = 0 [m].");
        prm.declare_entry("z max", "1e9", Double(),
                          "Members must also lie at z <= z max at t = 0 [m].");
        prm.declare_entry("velocity", "0, 0, 0", vector_pattern,
                          "Velocity for kind = velocity [m/s].");
        prm.declare_entry("axis point", "0, 0", List(Double(), 2, 2),
                          "x, y of the rotation axis [m].");
        prm.declare_entry("amplitude", "0", Double(-10.0, 10.0),
                          "Angle amplitude theta_0 [rad]. Range [-10, 10].");
        prm.declare_entry("frequency", "0", Double(0.0, 1.0e6),
                          "Frequency f [Hz]. Range [0, 1e6].");
        prm.declare_entry("angular rate", "0", Double(-1.0e4, 1.0e4),
                          "Constant rate omega_0 [rad/s]. Range [-1e4, 1e4].");
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }

  void parse_motion(dealii::ParameterHandler &prm,
                    std::vector<DemParameters::MotionSpec> &motion_groups)
  {
    prm.enter_subsection("motion");
    motion_groups.clear();
    const int n_groups = prm.get_integer("number of groups");
    for (int k = 0; k < n_groups; ++k)
      {
        prm.enter_subsection("group " + std::to_string(k));
        DemParameters::MotionSpec s;
        s.motion.kind =
          from_keyword(motion_kind_keywords, prm.get("kind"),
                       "dem/motion/group " + std::to_string(k) + "/kind");
        s.motion.translation_free = prm.get_bool("translation free");
        s.motion.rotation_free = prm.get_bool("rotation free");
        s.motion.applied_force = prm.get_double("applied force");
        s.motion.applied_torque = prm.get_double("applied torque");
        s.motion.body_mass = prm.get_double("body mass");
        s.motion.body_inertia = prm.get_double("body inertia");
        s.motion.tether_stiffness = prm.get_double("tether stiffness");
        s.motion.tether_damping = prm.get_double("tether damping");
        s.motion.tether_reference_radius =
          prm.get_double("tether reference radius");
        s.motion.tether_radial = prm.get_bool("tether radial");
        s.motion.radial_force = prm.get_double("radial force");
        s.id_min = static_cast<std::uint64_t>(prm.get_integer("id min"));
        s.id_max = static_cast<std::uint64_t>(prm.get_integer("id max"));
        s.z_min = prm.get_double("z min");
        s.z_max = prm.get_double("z max");
        const auto v = vector3(prm.get("velocity"));
        s.motion.vx = v[0];
        s.motion.vy = v[1];
        s.motion.vz = v[2];
        const auto axis =
          dealii::Utilities::split_string_list(prm.get("axis point"), ',');
        s.motion.axis_x = dealii::Utilities::string_to_double(axis[0]);
        s.motion.axis_y = dealii::Utilities::string_to_double(axis[1]);
        s.motion.amplitude = prm.get_double("amplitude");
        s.motion.frequency = prm.get_double("frequency");
        s.motion.angular_rate = prm.get_double("angular rate");
        motion_groups.push_back(s);
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }
} // namespace torshear::dem::internal
