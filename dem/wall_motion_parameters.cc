#include "dem/wall_motion_parameters.h"

#include "common/default_text.h"

#include <deal.II/base/utilities.h>

#include <string>
#include <vector>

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
        const DemParameters::PlaneSpec d;
        const WallPlane &wp = d.wall;
        prm.declare_entry("point",
                          default_text(
                            std::vector<double>{wp.px, wp.py, wp.pz}),
                          vector_pattern, "A point of the plane [m].");
        prm.declare_entry("normal",
                          default_text(
                            std::vector<double>{wp.nx, wp.ny, wp.nz}),
                          vector_pattern,
                          "Normal pointing to the particles [-]; need not "
                          "be unit length, must not be zero.");
        prm.declare_entry(
          "velocity", default_text(std::vector<double>{wp.vx, wp.vy, wp.vz}),
          vector_pattern, "Constant velocity of the plane [m/s].");
        prm.declare_entry("material", default_text(d.material),
                          dealii::Patterns::Anything(),
                          "Name of the plane's material [-].");
        prm.leave_subsection();
      }
    prm.declare_entry("number of cylinders", "0", Integer(0, max_cylinders),
                      "Number of 'cylinder k' subsections used [-]. Range "
                      "[0, 2].");
    for (unsigned int k = 0; k < max_cylinders; ++k)
      {
        prm.enter_subsection("cylinder " + std::to_string(k));
        const DemParameters::CylinderSpec d;
        prm.declare_entry(
          "axis point", default_text(std::vector<double>{d.wall.cx, d.wall.cy}),
          List(Double(), 2, 2), "x, y of the vertical axis [m].");
        prm.declare_entry("radius", default_text(d.wall.radius),
                          Double(1.0e-6, 1.0e3),
                          "Inner radius [m]. Range [1e-6, 1e3].");
        prm.declare_entry("z min", default_text(d.wall.z_min), Double(),
                          "Lower end of the cylinder [m].");
        prm.declare_entry("z max", default_text(d.wall.z_max), Double(),
                          "Upper end of the cylinder [m]; above 'z min'.");
        prm.declare_entry("angular velocity",
                          default_text(d.wall.angular_velocity),
                          Double(-1.0e4, 1.0e4),
                          "Spin about +z [rad/s]. Range [-1e4, 1e4].");
        prm.declare_entry("material", default_text(d.material),
                          dealii::Patterns::Anything(),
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

  namespace
  {
    using MotionSpec = DemParameters::MotionSpec;

    /** The kind of motion and the rigid body's entries. */
    void declare_group_body(dealii::ParameterHandler &prm, const MotionSpec &d)
    {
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
      prm.declare_entry("translation free",
                        default_text(d.motion.translation_free), Bool(),
                        "rigid_body: vertical translation free [-].");
      prm.declare_entry("rotation free", default_text(d.motion.rotation_free),
                        Bool(),
                        "rigid_body: rotation about the axis free under "
                        "'applied torque'; else theta(t) as for "
                        "rotation [-].");
      prm.declare_entry("applied force", default_text(d.motion.applied_force),
                        Double(-1e9, 1e9),
                        "rigid_body: axial force on the body, negative "
                        "downwards [N].");
      prm.declare_entry("applied torque", default_text(d.motion.applied_torque),
                        Double(-1e9, 1e9),
                        "rigid_body: torque about the axis [N m].");
      prm.declare_entry("body mass", default_text(d.motion.body_mass),
                        Double(0.0, 1e9),
                        "rigid_body: mass [kg]; 0: sum of the members.");
      prm.declare_entry("body inertia", default_text(d.motion.body_inertia),
                        Double(0.0, 1e9),
                        "rigid_body: moment of inertia about the axis "
                        "[kg m^2]; 0: from the members.");
    }

    /** The tethered group's entries. */
    void declare_group_tether(dealii::ParameterHandler &prm,
                              const MotionSpec &d)
    {
      prm.declare_entry("tether stiffness",
                        default_text(d.motion.tether_stiffness),
                        Double(0.0, 1e12),
                        "tethered: spring k of F = -k (x - x0) [N/m].");
      prm.declare_entry("radial force", default_text(d.motion.radial_force),
                        Double(0.0, 1e9),
                        "tethered: inward force on each member, e.g. "
                        "confining pressure x tributary area [N].");
      prm.declare_entry("tether damping", default_text(d.motion.tether_damping),
                        Double(0.0, 1e9),
                        "tethered: drag c of F = -c v [N s/m]. Range "
                        "[0, 1e9].");
      prm.declare_entry("tether radial", default_text(d.motion.tether_radial),
                        dealii::Patterns::Bool(),
                        "tethered: false keeps only the tangential and "
                        "vertical part of the spring [-].");
      prm.declare_entry("tether reference radius",
                        default_text(d.motion.tether_reference_radius),
                        Double(0.0, 1e3),
                        "tethered: > 0 moves each member's reference "
                        "radially to this distance from the axis; 0: "
                        "the initial position [m]. Range [0, 1e3].");
    }

    /** The members' selection and the prescribed velocity or rotation. */
    void declare_group_members(dealii::ParameterHandler &prm,
                               const MotionSpec &d)
    {
      prm.declare_entry("id min", default_text(d.id_min), Integer(0),
                        "Members: global ids in [id min, id max] [-].");
      prm.declare_entry("id max", default_text(d.id_max), Integer(0),
                        "See 'id min' [-].");
      prm.declare_entry("z min", default_text(d.z_min), Double(),
                        "Members must also lie at z >= z min at t = 0 [m].");
      prm.declare_entry("z max", default_text(d.z_max), Double(),
                        "Members must also lie at z <= z max at t = 0 [m].");
      prm.declare_entry("velocity",
                        default_text(std::vector<double>{d.motion.vx,
                                                         d.motion.vy,
                                                         d.motion.vz}),
                        vector_pattern, "Velocity for kind = velocity [m/s].");
      prm.declare_entry("axis point",
                        default_text(std::vector<double>{d.motion.axis_x,
                                                         d.motion.axis_y}),
                        List(Double(), 2, 2), "x, y of the rotation axis [m].");
      prm.declare_entry("amplitude", default_text(d.motion.amplitude),
                        Double(-10.0, 10.0),
                        "Angle amplitude theta_0 [rad]. Range [-10, 10].");
      prm.declare_entry("frequency", default_text(d.motion.frequency),
                        Double(0.0, 1.0e6),
                        "Frequency f [Hz]. Range [0, 1e6].");
      prm.declare_entry("angular rate", default_text(d.motion.angular_rate),
                        Double(-1.0e4, 1.0e4),
                        "Constant rate omega_0 [rad/s]. Range [-1e4, 1e4].");
    }
  } // namespace

  void declare_motion(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("motion");
    prm.declare_entry("number of groups", "0", Integer(0, max_motion_groups),
                      "Number of 'group k' subsections with prescribed "
                      "motion [-]. Range [0, 4].");
    for (unsigned int k = 0; k < max_motion_groups; ++k)
      {
        prm.enter_subsection("group " + std::to_string(k));
        const MotionSpec d;
        declare_group_body(prm, d);
        declare_group_tether(prm, d);
        declare_group_members(prm, d);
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
