#include <frost/base/input_error.h>
#include <frost/physics/material_parameters.h>
#include <frost/physics/stress_model_registry.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace frost
{
  namespace physics
  {
    namespace
    {
      struct Entry
      {
        std::string                     name, description;
        StressModelRegistry::Factory<2> make_2d;
        StressModelRegistry::Factory<3> make_3d;
      };

      /// The registered models, in registration order (constructed on first use, so that the
      /// registrations of other files' static initialisers find it).
      std::vector<Entry> &
      entries()
      {
        static std::vector<Entry> all;
        return all;
      }

      /// The entries by name: the order of static initialisation across files is not defined.
      std::vector<const Entry *>
      sorted_entries()
      {
        std::vector<const Entry *> sorted;
        for (const auto &e : entries())
          sorted.push_back(&e);
        std::sort(sorted.begin(),
                  sorted.end(),
                  [](const Entry *a, const Entry *b) { return a->name < b->name; });
        return sorted;
      }
    } // namespace


    bool
    StressModelRegistry::add(const std::string &name,
                             const std::string &description,
                             Factory<2>         make_2d,
                             Factory<3>         make_3d)
    {
      for (const auto &e : entries())
        AssertThrow(
            e.name != name,
            dealii::ExcMessage("Effective-stress model '" + name + "' is registered twice."));
      AssertThrow(name.find_first_of("|,") == std::string::npos,
                  dealii::ExcMessage("Effective-stress model names may not contain '|' or ','."));
      entries().push_back({name, description, std::move(make_2d), std::move(make_3d)});
      return true;
    }


    std::string
    StressModelRegistry::names()
    {
      std::string out;
      for (const Entry *e : sorted_entries())
        out += (out.empty() ? "" : "|") + e->name;
      return out;
    }


    std::string
    StressModelRegistry::descriptions()
    {
      std::string out;
      for (const Entry *e : sorted_entries())
        out += (out.empty() ? "" : " ") + e->name + ": " + e->description;
      return out;
    }


    template <int dim>
    std::unique_ptr<EffectiveStressModel<dim>>
    StressModelRegistry::create(const std::string &name, const StressModelContext &context)
    {
      for (const auto &e : entries())
        if (e.name == name)
        {
          std::unique_ptr<EffectiveStressModel<dim>> model;
          if constexpr (dim == 2)
            model = e.make_2d ? e.make_2d(context) : nullptr;
          else
            model = e.make_3d ? e.make_3d(context) : nullptr;
          if (!model)
            throw InputError("Entry 'Material/Effective stress model': the model '" + name +
                             "' is not available in " + std::to_string(dim) + "D.");
          return model;
        }
      throw InputError("Entry 'Material/Effective stress model': no model is called '" + name +
                       "'; the models are: " + names() + ".");
    }


    template <int dim>
    StressModels<dim>::StressModels(const StressModelContext &context)
    {
      const auto &names = context.material.stress_models;
      AssertThrow(!names.empty(), dealii::ExcMessage("A scene needs at least one material."));
      for (std::size_t k = 0; k < names.size(); ++k)
      {
        // Materials that name the same model share its instance: that of the first of them.
        const std::size_t first = std::find(names.begin(), names.end(), names[k]) - names.begin();
        if (first < k)
          model_of_material.push_back(model_of_material[first]);
        else
        {
          model_of_material.push_back(models.size());
          models.push_back(StressModelRegistry::create<dim>(names[k], context));
        }
      }
    }


    template <int dim>
    StressModels<dim>::StressModels(std::unique_ptr<EffectiveStressModel<dim>> model)
    {
      models.push_back(std::move(model));
      model_of_material.push_back(0);
    }


    template <int dim>
    double
    StressModels<dim>::p_wave_modulus() const
    {
      double M = 0;
      for (const auto &model : models)
        M = std::max(M, model->p_wave_modulus());
      return M;
    }


    template <int dim>
    void
    StressModels<dim>::copy_states(
        const std::vector<std::pair<unsigned long long, unsigned long long>> &pairs)
    {
      for (const auto &model : models)
        model->copy_states(pairs);
    }


    template <int dim>
    void
    StressModels<dim>::forget_states(const std::vector<unsigned long long> &ids)
    {
      for (const auto &model : models)
        model->forget_states(ids);
    }


    template <int dim>
    std::string
    StressModels<dim>::serialize() const
    {
      if (models.size() == 1)
        return models[0]->serialize();
      std::string out;
      for (const auto &model : models)
      {
        const std::string   state = model->serialize();
        const std::uint64_t size  = state.size();
        out.append(reinterpret_cast<const char *>(&size), sizeof(size));
        out += state;
      }
      return out;
    }


    template <int dim>
    void
    StressModels<dim>::deserialize(const std::string &bytes)
    {
      if (models.size() == 1)
      {
        models[0]->deserialize(bytes);
        return;
      }
      std::size_t pos = 0;
      for (const auto &model : models)
      {
        std::uint64_t size = 0;
        if (bytes.size() - pos < sizeof(size))
          throw std::runtime_error("the stress models' states end early");
        std::memcpy(&size, bytes.data() + pos, sizeof(size));
        pos += sizeof(size);
        if (bytes.size() - pos < size)
          throw std::runtime_error("the stress models' states end early");
        model->deserialize(bytes.substr(pos, size));
        pos += size;
      }
      if (pos != bytes.size())
        throw std::runtime_error("the stress models' states have trailing data");
    }


    template <int dim>
    void
    StressModels<dim>::save(ColumnWriter &out, const std::string &prefix) const
    {
      for (std::size_t k = 0; k < models.size(); ++k)
        models[k]->save(out, prefix + "model_" + std::to_string(k) + "/");
    }


    template <int dim>
    void
    StressModels<dim>::load(ColumnReader &in, const std::string &prefix)
    {
      for (std::size_t k = 0; k < models.size(); ++k)
        models[k]->load(in, prefix + "model_" + std::to_string(k) + "/");
    }


    template std::unique_ptr<EffectiveStressModel<2>>
    StressModelRegistry::create<2>(const std::string &, const StressModelContext &);
    template std::unique_ptr<EffectiveStressModel<3>>
    StressModelRegistry::create<3>(const std::string &, const StressModelContext &);
    template class StressModels<2>;
    template class StressModels<3>;
  } // namespace physics
} // namespace frost
