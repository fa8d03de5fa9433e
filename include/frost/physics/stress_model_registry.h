#pragma once

#include <frost/physics/effective_stress_model.h>

#include <deal.II/base/exceptions.h>

#include <functional>
#include <memory>
#include <mpi.h>
#include <ostream>
#include <string>
#include <vector>

namespace frost
{
  namespace physics
  {
    struct MaterialParameters;
    struct DemRveParameters;

    /// What a stress model is made from: the parameters of the scene, its communicator, and a
    /// stream for what its preparation reports (rank 0's standard output in a scene).
    struct StressModelContext
    {
      const MaterialParameters &material;
      const DemRveParameters   &rve;
      MPI_Comm                  comm;
      std::ostream             &log;
    };


    /**
     * The effective-stress models known by name, as ASPECT's plugins are: each model's source
     * file registers a factory for each dimension it supports (FROST_REGISTER_STRESS_MODEL), and
     * 'Material/Effective stress model' selects among the registered names. A new model is a new
     * file; nothing else changes.
     */
    class StressModelRegistry
    {
    public:
      template <int dim>
      using Factory =
          std::function<std::unique_ptr<EffectiveStressModel<dim>>(const StressModelContext &)>;

      /// Registers @p name (a model may give no factory for a dimension it does not support).
      static bool
      add(const std::string &name,
          const std::string &description,
          Factory<2>         make_2d,
          Factory<3>         make_3d);

      /// The registered names separated by '|' (for Patterns::Selection), sorted.
      static std::string
      names();

      /// "NAME: DESCRIPTION" of every model, sorted by name (for the parameter documentation).
      static std::string
      descriptions();

      /// Makes the model @p name; throws frost::InputError if it is unknown or not available in
      /// @p dim dimensions.
      template <int dim>
      static std::unique_ptr<EffectiveStressModel<dim>>
      create(const std::string &name, const StressModelContext &context);
    };


    /**
     * The effective-stress models of a scene, one per material: material k (the points'
     * PropertyLayout::material_id, from 'Material points/Material id') uses the k-th entry of
     * 'Material/Effective stress model'. Materials that name the same model share one instance,
     * so a model's points are all in one call and its record is one file.
     */
    template <int dim>
    class StressModels
    {
    public:
      /// Makes the model of every material of @p context.material.
      explicit StressModels(const StressModelContext &context);

      /// One model for all materials (tests, and scenes built by hand).
      explicit StressModels(std::unique_ptr<EffectiveStressModel<dim>> model);

      unsigned int
      n_materials() const
      {
        return static_cast<unsigned int>(model_of_material.size());
      }

      /// The distinct models (each once).
      unsigned int
      n_models() const
      {
        return static_cast<unsigned int>(models.size());
      }

      /// Index (< n_models()) of the model of material @p material_id.
      unsigned int
      model_index(const unsigned int material_id) const
      {
        AssertIndexRange(material_id, model_of_material.size());
        return model_of_material[material_id];
      }

      EffectiveStressModel<dim> &
      operator[](const unsigned int k)
      {
        return *models[k];
      }

      const EffectiveStressModel<dim> &
      operator[](const unsigned int k) const
      {
        return *models[k];
      }

      /// The largest p-wave modulus of the models (the critical time step's).
      double
      p_wave_modulus() const;

      /// Collective. Forwards split points' (source, child) pairs to every model
      /// (EffectiveStressModel::copy_states()).
      void
      copy_states(const std::vector<std::pair<unsigned long long, unsigned long long>> &pairs);

      /// Collective. Forwards the ids of points that are gone to every model
      /// (EffectiveStressModel::forget_states()).
      void
      forget_states(const std::vector<unsigned long long> &ids);

      /// The models' states for a checkpoint: one model's as it is; several models' each preceded
      /// by its size (8 bytes).
      std::string
      serialize() const;

      /// Collective. Restores serialize()'s states; throws std::runtime_error on malformed data.
      void
      deserialize(const std::string &bytes);

      /// Collective. The models' states as columns, model k's under PREFIX + "model_k/".
      void
      save(ColumnWriter &out, const std::string &prefix) const;

      /// Collective. Restores save()'s states; throws std::runtime_error on malformed data.
      void
      load(ColumnReader &in, const std::string &prefix);

    private:
      std::vector<std::unique_ptr<EffectiveStressModel<dim>>> models;
      std::vector<unsigned int>                               model_of_material;
    };
  } // namespace physics
} // namespace frost


/// Registers the model @p name with its factories (functions of a StressModelContext giving a
/// std::unique_ptr; nullptr for a dimension the model does not support), at namespace scope in the
/// model's source file (a file may register several). The registration runs when the library is
/// loaded (a static initialiser); Frost's library is shared, so every model file's registration
/// runs. A static build would have to keep the object files of the models (whole-archive).
#define FROST_REGISTER_STRESS_MODEL(name, description, make_2d, make_3d) \
  FROST_REGISTER_STRESS_MODEL_AT(__LINE__, name, description, make_2d, make_3d)
#define FROST_REGISTER_STRESS_MODEL_AT(line, name, description, make_2d, make_3d) \
  FROST_REGISTER_STRESS_MODEL_NAMED(line, name, description, make_2d, make_3d)
#define FROST_REGISTER_STRESS_MODEL_NAMED(line, name, description, make_2d, make_3d)     \
  namespace                                                                              \
  {                                                                                      \
    const bool frost_stress_model_registered_##line =                                    \
        ::frost::physics::StressModelRegistry::add(name, description, make_2d, make_3d); \
  }
