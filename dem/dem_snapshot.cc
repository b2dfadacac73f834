#include "dem/dem_snapshot.h"

#include "dem/dem_solver.h"

#include <deal.II/base/hdf5.h>

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <unordered_map>

namespace torshear::dem
{
  namespace
  {
    std::string snapshot_name(const unsigned int k)
    {
      char name[64];
      std::snprintf(name, sizeof name, "snapshot_%05u.h5", k);
      return name;
    }
  } // namespace

  DemSnapshot::DemSnapshot(const std::string &directory)
    : directory_(directory)
  {}

  namespace
  {
    /** The contacts as ParaView lines: rows of the two particles, forces. */
    struct ContactFields
    {
      std::vector<unsigned int> connectivity;
      std::vector<double> normal_force, tangential_force; ///< [N]
    };

    ContactFields
    contact_fields(const std::vector<ContactRecord> &contacts,
                   std::unordered_map<std::uint64_t, unsigned int> &position_of)
    {
      ContactFields out;
      for (const auto &c : contacts)
        {
          out.connectivity.push_back(position_of[c.id_i]);
          out.connectivity.push_back(position_of[c.id_j]);
          const double dx = c.xi - c.xj, dy = c.yi - c.yj, dz = c.zi - c.zj;
          const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
          const double fn = (c.fx * dx + c.fy * dy + c.fz * dz) / d;
          out.normal_force.push_back(fn);
          out.tangential_force.push_back(std::sqrt(
            std::max(0.0, c.fx * c.fx + c.fy * c.fy + c.fz * c.fz - fn * fn)));
        }
      return out;
    }
  } // namespace

  DemSnapshot::DemSnapshot(const std::string &directory,
                           const double restart_time)
    : DemSnapshot(directory)
  {
    take_over(restart_time);
  }

  namespace
  {
    /** What the index needs of a written snapshot; false if unreadable. */
    bool read_entry(const std::string &file, double &time,
                    unsigned int &n_particles, unsigned int &n_contacts)
    {
      const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
      if (f < 0)
        return false;
      bool ok = false;
      const hid_t a = H5Aopen(f, "time", H5P_DEFAULT);
      if (a >= 0)
        {
          ok = H5Aread(a, H5T_NATIVE_DOUBLE, &time) >= 0;
          H5Aclose(a);
        }
      const auto rows = [&](const char *path) -> long {
        if (H5Lexists(f, path, H5P_DEFAULT) <= 0)
          return -1;
        const hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
        const hid_t space = H5Dget_space(d);
        hsize_t dims[2] = {0, 0};
        H5Sget_simple_extent_dims(space, dims, nullptr);
        H5Sclose(space);
        H5Dclose(d);
        return static_cast<long>(dims[0]);
      };
      const long np = H5Lexists(f, "/particles", H5P_DEFAULT) > 0 ?
                        rows("/particles/radius") :
                        -1;
      const long nc = H5Lexists(f, "/contacts", H5P_DEFAULT) > 0 ?
                        rows("/contacts/connectivity") :
                        -1;
      H5Fclose(f);
      n_particles = np < 0 ? 0 : static_cast<unsigned int>(np);
      n_contacts = nc < 0 ? 0 : static_cast<unsigned int>(nc);
      return ok && np >= 0;
    }
  } // namespace

  void DemSnapshot::take_over(const double restart_time)
  {
    namespace fs = std::filesystem;
    if (!fs::is_directory(directory_))
      return;
    std::vector<std::string> names;
    for (const auto &e : fs::directory_iterator(directory_))
      {
        const std::string n = e.path().filename().string();
        if (n.size() == 17 && n.rfind("snapshot_", 0) == 0 &&
            n.substr(14) == ".h5")
          names.push_back(n);
      }
    std::sort(names.begin(), names.end());
    bool keep = true;
    for (const auto &n : names)
      {
        Entry e{0.0, n, 0, 0};
        // kept while numbered in sequence, readable and not after the
        // checkpoint; the rest is written again by the resumed run
        keep = keep && n == snapshot_name(n_written()) &&
               read_entry(directory_ + "/" + n, e.time, e.n_particles,
                          e.n_contacts) &&
               e.time <= restart_time * (1.0 + 1e-12);
        if (keep)
          entries_.push_back(e);
        else
          fs::remove(directory_ + "/" + n);
      }
    if (!entries_.empty())
      write_index();
  }

  void DemSnapshot::write(const DemSolver &solver)
  {
    using dealii::HDF5::File;
    const auto &p = solver.particles();
    const unsigned int n = p.n_local;
    std::vector<unsigned int> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](unsigned int a, unsigned int b) {
      return p.id[a] < p.id[b];
    });
    std::unordered_map<std::uint64_t, unsigned int> position_of;
    for (unsigned int k = 0; k < n; ++k)
      position_of[p.id[order[k]]] = k;
    auto vector3 = [&](const std::vector<double> &a,
                       const std::vector<double> &b,
                       const std::vector<double> &c) {
      std::vector<double> v(3 * static_cast<std::size_t>(n));
      for (unsigned int k = 0; k < n; ++k)
        {
          v[3 * k] = a[order[k]];
          v[3 * k + 1] = b[order[k]];
          v[3 * k + 2] = c[order[k]];
        }
      return v;
    };
    const auto contacts = solver.contact_forces();
    const ContactFields fields = contact_fields(contacts, position_of);
    const auto &connectivity = fields.connectivity;
    const auto &normal_force = fields.normal_force;
    const auto &tangential_force = fields.tangential_force;
    const std::string name = snapshot_name(n_written());
    const std::string file = directory_ + "/" + name;
    {
      File f(file + ".tmp", File::FileAccessMode::create);
      f.set_attribute("time", solver.time());
      f.set_attribute("time_units", std::string("s"));
      auto g = f.create_group("particles");
      auto put3 = [&](const char *field, const std::vector<double> &v,
                      const char *units) {
        auto ds = g.create_dataset<double>(field, {n, 3});
        ds.write(v);
        ds.set_attribute("units", std::string(units));
      };
      put3("position", vector3(p.x, p.y, p.z), "m");
      put3("velocity", vector3(p.vx, p.vy, p.vz), "m/s");
      put3("angular_velocity", vector3(p.wx, p.wy, p.wz), "rad/s");
      put3("force", vector3(p.fx, p.fy, p.fz), "N");
      std::vector<double> radius(n), id(n), material(n);
      for (unsigned int k = 0; k < n; ++k)
        {
          radius[k] = p.radius[order[k]];
          id[k] = static_cast<double>(p.id[order[k]]);
          material[k] = p.type[order[k]];
        }
      auto put1 = [&](auto &group, const char *field,
                      const std::vector<double> &v, const char *units) {
        auto ds = group.template create_dataset<double>(field, {v.size()});
        ds.write(v);
        ds.set_attribute("units", std::string(units));
      };
      put1(g, "radius", radius, "m");
      put1(g, "id", id, "-");
      put1(g, "material", material, "-");
      auto c = f.create_group("contacts");
      if (!contacts.empty())
        {
          auto ds = c.create_dataset<unsigned int>("connectivity",
                                                   {contacts.size(), 2});
          ds.write(connectivity);
          ds.set_attribute("units", std::string("particle row"));
          put1(c, "normal_force", normal_force, "N");
          put1(c, "tangential_force", tangential_force, "N");
        }
    }
    std::rename((file + ".tmp").c_str(), file.c_str());
    for (const auto &body : solver.coupled_bodies())
      body->write_snapshot(directory_, n_written(), solver.time());
    entries_.push_back(
      {solver.time(), name, n, static_cast<unsigned int>(contacts.size())});
    write_index();
  }

  void DemSnapshot::write_index() const
  {
    const std::string index = directory_ + "/snapshots.xmf";
    {
      std::ofstream x(index + ".tmp");
      x.precision(12);
      x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
           "<Grid Name=\"particles\" GridType=\"Collection\" "
           "CollectionType=\"Temporal\">\n";
      for (const auto &e : entries_)
        {
          x << " <Grid Name=\"t\" GridType=\"Collection\" "
               "CollectionType=\"Spatial\">\n  <Time Value=\""
            << e.time << "\"/>\n";
          x << "  <Grid Name=\"spheres\"><Topology TopologyType=\"Polyvertex\" "
               "NumberOfElements=\""
            << e.n_particles
            << "\"/>\n   <Geometry GeometryType=\"XYZ\"><DataItem Dimensions=\""
            << e.n_particles << " 3\" Format=\"HDF\" NumberType=\"Float\" "
            << "Precision=\"8\">" << e.file
            << ":/particles/position</DataItem></Geometry>\n";
          for (const char *a : {"radius", "id", "material"})
            x << "   <Attribute Name=\"" << a
              << "\" Center=\"Node\"><DataItem Dimensions=\"" << e.n_particles
              << "\" Format=\"HDF\" NumberType=\"Float\" Precision=\"8\">"
              << e.file << ":/particles/" << a << "</DataItem></Attribute>\n";
          for (const char *a : {"velocity", "force"})
            x << "   <Attribute Name=\"" << a
              << "\" Center=\"Node\" AttributeType=\"Vector\"><DataItem "
                 "Dimensions=\""
              << e.n_particles << " 3\" Format=\"HDF\" NumberType=\"Float\" "
              << "Precision=\"8\">" << e.file << ":/particles/" << a
              << "</DataItem></Attribute>\n";
          x << "  </Grid>\n";
          if (e.n_contacts > 0)
            {
              x << "  <Grid Name=\"contacts\"><Topology TopologyType=\"Polyline\" "
                   "NodesPerElement=\"2\" NumberOfElements=\""
                << e.n_contacts << "\"><DataItem Dimensions=\"" << e.n_contacts
                << " 2\" Format=\"HDF\" NumberType=\"UInt\" Precision=\"4\">"
                << e.file << ":/contacts/connectivity</DataItem></Topology>\n"
                << "   <Geometry GeometryType=\"XYZ\"><DataItem Dimensions=\""
                << e.n_particles << " 3\" Format=\"HDF\" NumberType=\"Float\" "
                << "Precision=\"8\">" << e.file
                << ":/particles/position</DataItem></Geometry>\n";
              for (const char *a : {"normal_force", "tangential_force"})
                x << "   <Attribute Name=\"" << a
                  << "\" Center=\"Cell\"><DataItem Dimensions=\""
                  << e.n_contacts
                  << "\" Format=\"HDF\" NumberType=\"Float\" Precision=\"8\">"
                  << e.file << ":/contacts/" << a
                  << "</DataItem></Attribute>\n";
              x << "  </Grid>\n";
            }
          x << " </Grid>\n";
        }
      x << "</Grid>\n</Domain>\n</Xdmf>\n";
    }
    std::rename((index + ".tmp").c_str(), index.c_str());
  }
} // namespace torshear::dem
