// Spheres against the FE membrane: the candidate search and the forces.
#include "coupling/exchange/membrane_contact.h"

#include "coupling/exchange/closest_point.h"
#include "dem/contact_models/damping_viscoelastic.h"
#include "dem/contact_models/normal_hertz.h"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>

namespace torshear::coupling
{
  namespace bg = boost::geometry;
  using BoxPoint = bg::model::point<double, 3, bg::cs::cartesian>;
  using Box = bg::model::box<BoxPoint>;

  double membrane_contact_modulus(const double es, const double nus,
                                  const double em, const double num)
  {
    return 1.0 / ((1.0 - nus * nus) / es + (1.0 - num * num) / em);
  }

  MembraneContact::MembraneContact(const fem::MembraneKernelData &kernel,
                                   const double e_star, const double skin,
                                   const double restitution)
    : cells_(kernel.cells)
    , e_star_(e_star)
    , skin_(skin)
  {
    if (restitution < 1.0)
      {
        const double l = std::log(restitution);
        beta_ = l / std::sqrt(l * l + M_PI * M_PI);
      }
  }

  bool MembraneContact::stale(const SphereView &s,
                              const fem::NodalVectors &m) const
  {
    if (sx_.size() != s.n || built_.x.size() != m.x.size())
      return true;
    double ds = 0.0, dm = 0.0;
    for (unsigned int i = 0; i < s.n; ++i)
      ds = std::max(ds, std::pow(s.x[i] - sx_[i], 2) +
                          std::pow(s.y[i] - sy_[i], 2) +
                          std::pow(s.z[i] - sz_[i], 2));
    for (unsigned int n = 0; n < m.x.size(); ++n)
      dm = std::max(dm, std::pow(m.x[n] - built_.x[n], 2) +
                          std::pow(m.y[n] - built_.y[n], 2) +
                          std::pow(m.z[n] - built_.z[n], 2));
    return std::sqrt(ds) + std::sqrt(dm) > skin_;
  }

  void MembraneContact::build(const SphereView &s, const fem::NodalVectors &m)
  {
    const double h = 0.5 * skin_;
    std::vector<std::pair<Box, unsigned int>> boxes;
    boxes.reserve(cells_.size());
    for (unsigned int c = 0; c < cells_.size(); ++c)
      {
        double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
        for (const unsigned int n : cells_[c])
          {
            const double p[3] = {m.x[n], m.y[n], m.z[n]};
            for (unsigned int d = 0; d < 3; ++d)
              {
                lo[d] = std::min(lo[d], p[d] - h);
                hi[d] = std::max(hi[d], p[d] + h);
              }
          }
        boxes.emplace_back(Box(BoxPoint(lo[0], lo[1], lo[2]),
                               BoxPoint(hi[0], hi[1], hi[2])),
                           c);
      }
    const bg::index::rtree<std::pair<Box, unsigned int>,
                           bg::index::quadratic<16>>
      tree(boxes.begin(), boxes.end());
    offsets_.assign(1, 0);
    candidates_.clear();
    std::vector<std::pair<Box, unsigned int>> hits;
    for (unsigned int i = 0; i < s.n; ++i)
      {
        const double r = s.radius[i] + h + offset_;
        hits.clear();
        tree.query(bg::index::intersects(
                     Box(BoxPoint(s.x[i] - r, s.y[i] - r, s.z[i] - r),
                         BoxPoint(s.x[i] + r, s.y[i] + r, s.z[i] + r))),
                   std::back_inserter(hits));
        for (const auto &hit : hits)
          candidates_.push_back(hit.second);
        offsets_.push_back(static_cast<unsigned int>(candidates_.size()));
      }
    if (node_penalty_)
      collect_candidate_nodes(s.n);
    sx_.assign(s.x, s.x + s.n);
    sy_.assign(s.y, s.y + s.n);
    sz_.assign(s.z, s.z + s.n);
    built_ = m;
    ++n_builds_;
  }

  void MembraneContact::collect_candidate_nodes(const unsigned int n_spheres)
  {
    node_offsets_.assign(1, 0);
    node_candidates_.clear();
    for (unsigned int i = 0; i < n_spheres; ++i)
      {
        const auto first = node_candidates_.size();
        for (unsigned int k = offsets_[i]; k < offsets_[i + 1]; ++k)
          for (const unsigned int n : cells_[candidates_[k]])
            node_candidates_.push_back(n);
        const auto begin = node_candidates_.begin() + first;
        std::sort(begin, node_candidates_.end());
        node_candidates_.erase(std::unique(begin, node_candidates_.end()),
                               node_candidates_.end());
        node_offsets_.push_back(
          static_cast<unsigned int>(node_candidates_.size()));
      }
  }

  MembraneContact::Touch
  MembraneContact::deepest_touch(const SphereView &s, const unsigned int i,
                                 const fem::NodalVectors &m) const
  {
    const double c[3] = {s.x[i], s.y[i], s.z[i]};
    Touch t;
    for (unsigned int k = offsets_[i]; k < offsets_[i + 1]; ++k)
      {
        const auto &cell = cells_[candidates_[k]];
        double v[4][3];
        for (unsigned int a = 0; a < 4; ++a)
          {
            v[a][0] = m.x[cell[a]];
            v[a][1] = m.y[cell[a]];
            v[a][2] = m.z[cell[a]];
          }
        const SurfacePoint p = closest_point_on_quad(v, c);
        const double side = (c[0] - p.point[0]) * p.normal[0] +
                            (c[1] - p.point[1]) * p.normal[1] +
                            (c[2] - p.point[2]) * p.normal[2];
        // inside (below the outward normal) or crossed over. Where the
        // closest point is inside the cell, c - p is along the normal
        // (side = +-d); on an edge or corner it is along the normal only if
        // the surface is smooth there: a grain that the membrane wraps
        // around lies beside a tilted neighbour (side << d), not beyond it
        const bool crossed = side > 0.9 * p.distance;
        const double overlap =
          crossed ? s.radius[i] + p.distance : s.radius[i] - p.distance;
        if (overlap > t.overlap)
          {
            t.overlap = overlap;
            t.point = p;
            t.cell = candidates_[k];
          }
      }
    return t;
  }

  // normal velocity of the sphere relative to the membrane's point, > 0
  // when the sphere moves outwards (closing)
  double MembraneContact::closing_speed(const SphereView &s,
                                        const unsigned int i, const Touch &t,
                                        const double (&shape)[4]) const
  {
    const double *n = t.point.normal;
    double vn = s.vx[i] * n[0] + s.vy[i] * n[1] + s.vz[i] * n[2];
    for (unsigned int a = 0; a < 4; ++a)
      {
        const unsigned int node = cells_[t.cell][a];
        vn -=
          shape[a] * (velocity_->x[node] * n[0] + velocity_->y[node] * n[1] +
                      velocity_->z[node] * n[2]);
      }
    return vn;
  }

  double MembraneContact::reduced_mass(const double sphere, const Touch &t,
                                       const double (&shape)[4]) const
  {
    if (!mass_)
      return sphere;
    double inverse = 0.0; // 1 / m_p = sum N_a^2 / m_a
    for (unsigned int a = 0; a < 4; ++a)
      inverse += shape[a] * shape[a] / (*mass_)[cells_[t.cell][a]];
    return sphere / (1.0 + sphere * inverse);
  }

  void MembraneContact::use_node_penalty(const double stiffness_per_area,
                                         std::vector<double> node_area,
                                         const double offset)
  {
    node_penalty_ = true;
    stiffness_per_area_ = stiffness_per_area;
    node_area_ = std::move(node_area);
    offset_ = offset;
    invalidate(); // the lists of a build before hold no nodes
  }

  bool MembraneContact::node_touch(const SphereView &s, const unsigned int i,
                                   const fem::NodalVectors &m,
                                   const unsigned int n, fem::NodalVectors &f)
  {
    const double d[3] = {m.x[n] - s.x[i], m.y[n] - s.y[i], m.z[n] - s.z[i]};
    const double dist = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double overlap = s.radius[i] + offset_ - dist;
    if (overlap <= 0.0 || dist <= 0.0)
      return false;
    const double u[3] = {d[0] / dist, d[1] / dist, d[2] / dist};
    const double k = stiffness_per_area_ * node_area_[n];
    double fn = k * overlap;
    energy_ += 0.5 * k * overlap * overlap;
    largest_overlap_ = std::max(largest_overlap_, overlap);
    largest_stiffness_ = std::max(largest_stiffness_, k);
    if (beta_ < 0.0 && s.vx && s.mass && velocity_ && mass_)
      {
        // closing: the sphere moving towards the node along u
        const double vc = (s.vx[i] - velocity_->x[n]) * u[0] +
                          (s.vy[i] - velocity_->y[n]) * u[1] +
                          (s.vz[i] - velocity_->z[n]) * u[2];
        const double ms = s.mass[i], mn = (*mass_)[n];
        const double gamma =
          dem::ViscoelasticDamping::coefficient({beta_}, k,
                                                ms * mn / (ms + mn));
        fn += gamma * vc;
        dissipation_rate_ += gamma * vc * vc;
      }
    f.x[n] += fn * u[0];
    f.y[n] += fn * u[1];
    f.z[n] += fn * u[2];
    s.fx[i] -= fn * u[0];
    s.fy[i] -= fn * u[1];
    s.fz[i] -= fn * u[2];
    return true;
  }

  unsigned int MembraneContact::add_node_forces(const SphereView &s,
                                                const fem::NodalVectors &m,
                                                fem::NodalVectors &f)
  {
    unsigned int n_contacts = 0;
    for (unsigned int i = 0; i < s.n; ++i)
      {
        bool touching = false;
        for (unsigned int k = node_offsets_[i]; k < node_offsets_[i + 1]; ++k)
          touching = node_touch(s, i, m, node_candidates_[k], f) || touching;
        n_contacts += touching ? 1u : 0u;
      }
    return n_contacts;
  }

  unsigned int MembraneContact::add_forces(const SphereView &s,
                                           const fem::NodalVectors &m,
                                           fem::NodalVectors &f)
  {
    if (stale(s, m))
      build(s, m);
    energy_ = 0.0;
    largest_overlap_ = 0.0;
    dissipation_rate_ = 0.0;
    largest_stiffness_ = 0.0;
    if (node_penalty_)
      return add_node_forces(s, m, f);
    const bool damped = beta_ < 0.0 && s.vx && s.mass && velocity_;
    unsigned int n_contacts = 0;
    for (unsigned int i = 0; i < s.n; ++i)
      {
        const Touch t = deepest_touch(s, i, m);
        if (t.overlap <= 0.0)
          continue;
        const auto hertz =
          dem::HertzNormal::evaluate({e_star_}, t.overlap, s.radius[i]);
        energy_ += hertz.elastic_energy;
        largest_overlap_ = std::max(largest_overlap_, t.overlap);
        largest_stiffness_ = std::max(largest_stiffness_, hertz.stiffness);
        ++n_contacts;
        const double xi = t.point.xi, eta = t.point.eta;
        const double shape[4] = {(1 - xi) * (1 - eta), xi * (1 - eta),
                                 (1 - xi) * eta, xi * eta};
        double fn = hertz.elastic_force;
        if (damped)
          {
            const double vn = closing_speed(s, i, t, shape);
            const double gamma = dem::ViscoelasticDamping::coefficient(
              {beta_}, hertz.stiffness, reduced_mass(s.mass[i], t, shape));
            fn += gamma * vn;
            dissipation_rate_ += gamma * vn * vn;
          }
        const double *n = t.point.normal;
        s.fx[i] -= fn * n[0];
        s.fy[i] -= fn * n[1];
        s.fz[i] -= fn * n[2];
        for (unsigned int a = 0; a < 4; ++a)
          {
            const unsigned int node = cells_[t.cell][a];
            f.x[node] += shape[a] * fn * n[0];
            f.y[node] += shape[a] * fn * n[1];
            f.z[node] += shape[a] * fn * n[2];
          }
      }
    return n_contacts;
  }
} // namespace torshear::coupling
