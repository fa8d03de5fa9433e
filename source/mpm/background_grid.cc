#include <frost/mpm/background_grid.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/grid/grid_generator.h>

#include <iterator>
#include <utility>
#include <vector>

namespace frost
{
  namespace mpm
  {
    MeshChangedSignal::Connection::Connection(Connection &&other) noexcept
    {
      *this = std::move(other);
    }


    MeshChangedSignal::Connection &
    MeshChangedSignal::Connection::operator=(Connection &&other) noexcept
    {
      if (this != &other)
      {
        disconnect();
        signal       = other.signal;
        slot         = other.slot;
        other.signal = nullptr;
      }
      return *this;
    }


    MeshChangedSignal::Connection::~Connection()
    {
      disconnect();
    }


    void
    MeshChangedSignal::Connection::disconnect()
    {
      if (signal != nullptr)
        signal->slots.erase(slot);
      signal = nullptr;
    }


    MeshChangedSignal::Connection
    MeshChangedSignal::connect(std::function<void()> f) const
    {
      slots.push_back(std::move(f));
      Connection c;
      c.signal = this;
      c.slot   = std::prev(slots.end());
      return c;
    }


    void
    MeshChangedSignal::operator()() const
    {
      for (const auto &f : slots)
        f();
    }


    template <int dim>
    BackgroundGrid<dim>::BackgroundGrid(MPI_Comm comm)
        : comm(comm)
        , triangulation(comm)
        , fe(1)
        , dof_handler(triangulation)
    {
    }


    template <int dim>
    void
    BackgroundGrid<dim>::create(const GridParameters<dim> &parameters, const std::string &forest)
    {
      std::vector<unsigned int> repetitions(parameters.cells.begin(), parameters.cells.end());
      dealii::GridGenerator::subdivided_hyper_rectangle(triangulation,
                                                        repetitions,
                                                        parameters.lower,
                                                        parameters.upper,
                                                        /*colorize=*/true);
      // load() replaces the refinement of the coarse mesh: it must come before any.
      if (forest.empty())
        triangulation.refine_global(parameters.global_refinements);
      else
        triangulation.load(forest);
      lower            = parameters.lower;
      upper            = parameters.upper;
      rank_independent = parameters.rank_independent;
      setup_dofs();
    }


    template <int dim>
    void
    BackgroundGrid<dim>::reload(const GridParameters<dim> &parameters, const std::string &forest)
    {
      dof_handler.clear();
      triangulation.clear();
      create(parameters, forest);
    }


    template <int dim>
    void
    BackgroundGrid<dim>::on_mesh_changed(const bool distribute_dofs)
    {
      if (distribute_dofs)
        setup_dofs();
      else
        build_index_sets_and_constraints();
      ++n_mesh_changes;
      mesh_changed();
    }


    template <int dim>
    void
    BackgroundGrid<dim>::setup_dofs()
    {
      dof_handler.distribute_dofs(fe);
      build_index_sets_and_constraints();
    }


    template <int dim>
    void
    BackgroundGrid<dim>::build_index_sets_and_constraints()
    {
      locally_owned_dofs = dof_handler.locally_owned_dofs();
      dealii::DoFTools::extract_locally_relevant_dofs(dof_handler, locally_relevant_dofs);
      constraints.clear();
      constraints.reinit(locally_relevant_dofs);
      dealii::DoFTools::make_hanging_node_constraints(dof_handler, constraints);
      // A point's GIMP domain reaches into the ghost cells, and a node between a ghost and an
      // artificial cell may hang where this rank cannot see it: the owners' constraints of all
      // relevant nodes, so that every rank weighs such a node as its owner does.
      constraints.make_consistent_in_parallel(locally_owned_dofs, locally_relevant_dofs, comm);
      constraints.close();
    }

    template class BackgroundGrid<2>;
  } // namespace mpm
} // namespace frost
