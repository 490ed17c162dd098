! Tether's Fortran 2003 module: the C API (adapters/c, tether/tetherc.h) through iso_c_binding,
! with Fortran strings (trailing blanks ignored), logical results and the C API's array
! conventions (counts of vertices, elements or points; values vertex by vertex).
!
!   use tether
!   call tether_create_participant("SolverOne", "precice-config.xml", 0, 1)
!
! Errors end the program with exit status 1 and a message naming the C function, as in C.
module tether
  use, intrinsic :: iso_c_binding, only: c_char, c_int, c_double, c_null_char
  implicit none
  private

  public :: tether_create_participant, tether_create_participant_with_communicator
  public :: tether_initialize, tether_advance, tether_finalize
  public :: tether_get_mesh_dimensions, tether_get_data_dimensions
  public :: tether_is_coupling_ongoing, tether_is_time_window_complete
  public :: tether_get_max_time_step_size
  public :: tether_requires_initial_data, tether_requires_writing_checkpoint
  public :: tether_requires_reading_checkpoint
  public :: tether_requires_mesh_connectivity_for, tether_reset_mesh
  public :: tether_set_mesh_vertex, tether_get_mesh_vertex_size, tether_set_mesh_vertices
  public :: tether_set_mesh_edge, tether_set_mesh_edges
  public :: tether_set_mesh_triangle, tether_set_mesh_triangles
  public :: tether_set_mesh_quad, tether_set_mesh_quads
  public :: tether_set_mesh_tetrahedron, tether_set_mesh_tetrahedra
  public :: tether_write_data, tether_read_data
  public :: tether_write_and_map_data, tether_map_and_read_data
  public :: tether_set_mesh_access_region, tether_get_mesh_vertex_ids_and_coordinates
  public :: tether_requires_gradient_data_for, tether_write_gradient_data
  public :: tether_start_profiling_section, tether_stop_last_profiling_section

  interface
    subroutine c_create(name, config, rank, size) bind(C, name="tetherc_createParticipant")
      import :: c_char, c_int
      character(kind=c_char), dimension(*), intent(in) :: name, config
      integer(c_int), value :: rank, size
    end subroutine
    subroutine c_create_comm(name, config, rank, size, comm) &
        bind(C, name="tetherc_createParticipant_withFortranCommunicator")
      import :: c_char, c_int
      character(kind=c_char), dimension(*), intent(in) :: name, config
      integer(c_int), value :: rank, size, comm
    end subroutine
    subroutine c_initialize() bind(C, name="tetherc_initialize")
    end subroutine
    subroutine c_advance(dt) bind(C, name="tetherc_advance")
      import :: c_double
      real(c_double), value :: dt
    end subroutine
    subroutine c_finalize() bind(C, name="tetherc_finalize")
    end subroutine
    integer(c_int) function c_mesh_dimensions(mesh) bind(C, name="tetherc_getMeshDimensions")
      import :: c_char, c_int
      character(kind=c_char), dimension(*), intent(in) :: mesh
    end function
    integer(c_int) function c_data_dimensions(mesh, data) &
        bind(C, name="tetherc_getDataDimensions")
      import :: c_char, c_int
      character(kind=c_char), dimension(*), intent(in) :: mesh, data
    end function
    integer(c_int) function c_is_coupling_ongoing() bind(C, name="tetherc_isCouplingOngoing")
      import :: c_int
    end function
    integer(c_int) function c_is_time_window_complete() &
        bind(C, name="tetherc_isTimeWindowComplete")
      import :: c_int
    end function
    real(c_double) function c_max_time_step_size() bind(C, name="tetherc_getMaxTimeStepSize")
      import :: c_double
    end function
    integer(c_int) function c_requires_initial_data() bind(C, name="tetherc_requiresInitialData")
      import :: c_int
    end function
    integer(c_int) function c_requires_writing_checkpoint() &
        bind(C, name="tetherc_requiresWritingCheckpoint")
      import :: c_int
    end function
    integer(c_int) function c_requires_reading_checkpoint() &
        bind(C, name="tetherc_requiresReadingCheckpoint")
      import :: c_int
    end function
    integer(c_int) function c_requires_connectivity(mesh) &
        bind(C, name="tetherc_requiresMeshConnectivityFor")
      import :: c_char, c_int
      character(kind=c_char), dimension(*), intent(in) :: mesh
    end function
    subroutine c_reset_mesh(mesh) bind(C, name="tetherc_resetMesh")
      import :: c_char
      character(kind=c_char), dimension(*), intent(in) :: mesh
    end subroutine
    integer(c_int) function c_set_vertex(mesh, position) bind(C, name="tetherc_setMeshVertex")
      import :: c_char, c_int, c_double
      character(kind=c_char), dimension(*), intent(in) :: mesh
      real(c_double), dimension(*), intent(in) :: position
    end function
    integer(c_int) function c_vertex_size(mesh) bind(C, name="tetherc_getMeshVertexSize")
      import :: c_char, c_int
      character(kind=c_char), dimension(*), intent(in) :: mesh
    end function
    subroutine c_set_vertices(mesh, size, positions, ids) bind(C, name="tetherc_setMeshVertices")
      import :: c_char, c_int, c_double
      character(kind=c_char), dimension(*), intent(in) :: mesh
      integer(c_int), value :: size
      real(c_double), dimension(*), intent(in) :: positions
      integer(c_int), dimension(*), intent(out) :: ids
    end subroutine
    subroutine c_set_edge(mesh, a, b) bind(C, name="tetherc_setMeshEdge")
      import :: c_char, c_int
      character(kind=c_char), dimension(*), intent(in) :: mesh
      integer(c_int), value :: a, b
    end subroutine
    subroutine c_set_triangle(mesh, a, b, c) bind(C, name="tetherc_setMeshTriangle")
      import :: c_char, c_int
      character(kind=c_char), dimension(*), intent(in) :: mesh
      integer(c_int), value :: a, b, c
    end subroutine
    subroutine c_set_quad(mesh, a, b, c, d) bind(C, name="tetherc_setMeshQuad")
      import :: c_char, c_int
      character(kind=c_char), dimension(*), intent(in) :: mesh
      integer(c_int), value :: a, b, c, d
    end subroutine
    subroutine c_set_tetrahedron(mesh, a, b, c, d) bind(C, name="tetherc_setMeshTetrahedron")
      import :: c_char, c_int
      character(kind=c_char), dimension(*), intent(in) :: mesh
      integer(c_int), value :: a, b, c, d
    end subroutine
    subroutine c_write_data(mesh, data, size, ids, values) bind(C, name="tetherc_writeData")
      import :: c_char, c_int, c_double
      character(kind=c_char), dimension(*), intent(in) :: mesh, data
      integer(c_int), value :: size
      integer(c_int), dimension(*), intent(in) :: ids
      real(c_double), dimension(*), intent(in) :: values
    end subroutine
    subroutine c_read_data(mesh, data, size, ids, time, values) bind(C, name="tetherc_readData")
      import :: c_char, c_int, c_double
      character(kind=c_char), dimension(*), intent(in) :: mesh, data
      integer(c_int), value :: size
      integer(c_int), dimension(*), intent(in) :: ids
      real(c_double), value :: time
      real(c_double), dimension(*), intent(out) :: values
    end subroutine
    subroutine c_write_and_map(mesh, data, size, coordinates, values) &
        bind(C, name="tetherc_writeAndMapData")
      import :: c_char, c_int, c_double
      character(kind=c_char), dimension(*), intent(in) :: mesh, data
      integer(c_int), value :: size
      real(c_double), dimension(*), intent(in) :: coordinates, values
    end subroutine
    subroutine c_map_and_read(mesh, data, size, coordinates, time, values) &
        bind(C, name="tetherc_mapAndReadData")
      import :: c_char, c_int, c_double
      character(kind=c_char), dimension(*), intent(in) :: mesh, data
      integer(c_int), value :: size
      real(c_double), dimension(*), intent(in) :: coordinates
      real(c_double), value :: time
      real(c_double), dimension(*), intent(out) :: values
    end subroutine
    subroutine c_access_region(mesh, box) bind(C, name="tetherc_setMeshAccessRegion")
      import :: c_char, c_double
      character(kind=c_char), dimension(*), intent(in) :: mesh
      real(c_double), dimension(*), intent(in) :: box
    end subroutine
    subroutine c_ids_and_coordinates(mesh, size, ids, coordinates) &
        bind(C, name="tetherc_getMeshVertexIDsAndCoordinates")
      import :: c_char, c_int, c_double
      character(kind=c_char), dimension(*), intent(in) :: mesh
      integer(c_int), value :: size
      integer(c_int), dimension(*), intent(out) :: ids
      real(c_double), dimension(*), intent(out) :: coordinates
    end subroutine
    integer(c_int) function c_requires_gradient(mesh, data) &
        bind(C, name="tetherc_requiresGradientDataFor")
      import :: c_char, c_int
      character(kind=c_char), dimension(*), intent(in) :: mesh, data
    end function
    subroutine c_write_gradient(mesh, data, size, ids, gradients) &
        bind(C, name="tetherc_writeGradientData")
      import :: c_char, c_int, c_double
      character(kind=c_char), dimension(*), intent(in) :: mesh, data
      integer(c_int), value :: size
      integer(c_int), dimension(*), intent(in) :: ids
      real(c_double), dimension(*), intent(in) :: gradients
    end subroutine
    subroutine c_start_section(name) bind(C, name="tetherc_startProfilingSection")
      import :: c_char
      character(kind=c_char), dimension(*), intent(in) :: name
    end subroutine
    subroutine c_stop_section() bind(C, name="tetherc_stopLastProfilingSection")
    end subroutine
  end interface

  ! The element setters: ids of 2, 3, 4 or 4 vertices per element.
  interface
    subroutine c_set_edges(mesh, size, vertices) bind(C, name="tetherc_setMeshEdges")
      import :: c_char, c_int
      character(kind=c_char), dimension(*), intent(in) :: mesh
      integer(c_int), value :: size
      integer(c_int), dimension(*), intent(in) :: vertices
    end subroutine
    subroutine c_set_triangles(mesh, size, vertices) bind(C, name="tetherc_setMeshTriangles")
      import :: c_char, c_int
      character(kind=c_char), dimension(*), intent(in) :: mesh
      integer(c_int), value :: size
      integer(c_int), dimension(*), intent(in) :: vertices
    end subroutine
    subroutine c_set_quads(mesh, size, vertices) bind(C, name="tetherc_setMeshQuads")
      import :: c_char, c_int
      character(kind=c_char), dimension(*), intent(in) :: mesh
      integer(c_int), value :: size
      integer(c_int), dimension(*), intent(in) :: vertices
    end subroutine
    subroutine c_set_tetrahedra(mesh, size, vertices) bind(C, name="tetherc_setMeshTetrahedra")
      import :: c_char, c_int
      character(kind=c_char), dimension(*), intent(in) :: mesh
      integer(c_int), value :: size
      integer(c_int), dimension(*), intent(in) :: vertices
    end subroutine
  end interface

contains

  ! A Fortran string as a NUL-terminated C string, trailing blanks dropped.
  pure function c_str(s) result(c)
    character(len=*), intent(in) :: s
    character(kind=c_char, len=len_trim(s) + 1) :: c
    c = trim(s)//c_null_char
  end function

  subroutine tether_create_participant(name, config, rank, size)
    character(len=*), intent(in) :: name, config
    integer(c_int), intent(in) :: rank, size
    call c_create(c_str(name), c_str(config), rank, size)
  end subroutine

  ! comm: the solver's Fortran MPI communicator handle (an INTEGER from `use mpi`; with
  ! `use mpi_f08` pass comm%MPI_VAL), converted to C's with MPI_Comm_f2c.
  subroutine tether_create_participant_with_communicator(name, config, rank, size, comm)
    character(len=*), intent(in) :: name, config
    integer(c_int), intent(in) :: rank, size, comm
    call c_create_comm(c_str(name), c_str(config), rank, size, comm)
  end subroutine

  subroutine tether_initialize()
    call c_initialize()
  end subroutine

  subroutine tether_advance(dt)
    real(c_double), intent(in) :: dt
    call c_advance(dt)
  end subroutine

  subroutine tether_finalize()
    call c_finalize()
  end subroutine

  integer(c_int) function tether_get_mesh_dimensions(mesh)
    character(len=*), intent(in) :: mesh
    tether_get_mesh_dimensions = c_mesh_dimensions(c_str(mesh))
  end function

  integer(c_int) function tether_get_data_dimensions(mesh, data)
    character(len=*), intent(in) :: mesh, data
    tether_get_data_dimensions = c_data_dimensions(c_str(mesh), c_str(data))
  end function

  logical function tether_is_coupling_ongoing()
    tether_is_coupling_ongoing = c_is_coupling_ongoing() /= 0
  end function

  logical function tether_is_time_window_complete()
    tether_is_time_window_complete = c_is_time_window_complete() /= 0
  end function

  real(c_double) function tether_get_max_time_step_size()
    tether_get_max_time_step_size = c_max_time_step_size()
  end function

  logical function tether_requires_initial_data()
    tether_requires_initial_data = c_requires_initial_data() /= 0
  end function

  logical function tether_requires_writing_checkpoint()
    tether_requires_writing_checkpoint = c_requires_writing_checkpoint() /= 0
  end function

  logical function tether_requires_reading_checkpoint()
    tether_requires_reading_checkpoint = c_requires_reading_checkpoint() /= 0
  end function

  logical function tether_requires_mesh_connectivity_for(mesh)
    character(len=*), intent(in) :: mesh
    tether_requires_mesh_connectivity_for = c_requires_connectivity(c_str(mesh)) /= 0
  end function

  subroutine tether_reset_mesh(mesh)
    character(len=*), intent(in) :: mesh
    call c_reset_mesh(c_str(mesh))
  end subroutine

  integer(c_int) function tether_set_mesh_vertex(mesh, position)
    character(len=*), intent(in) :: mesh
    real(c_double), intent(in) :: position(*)
    tether_set_mesh_vertex = c_set_vertex(c_str(mesh), position)
  end function

  integer(c_int) function tether_get_mesh_vertex_size(mesh)
    character(len=*), intent(in) :: mesh
    tether_get_mesh_vertex_size = c_vertex_size(c_str(mesh))
  end function

  subroutine tether_set_mesh_vertices(mesh, size, positions, ids)
    character(len=*), intent(in) :: mesh
    integer(c_int), intent(in) :: size
    real(c_double), intent(in) :: positions(*)
    integer(c_int), intent(out) :: ids(*)
    call c_set_vertices(c_str(mesh), size, positions, ids)
  end subroutine

  subroutine tether_set_mesh_edge(mesh, a, b)
    character(len=*), intent(in) :: mesh
    integer(c_int), intent(in) :: a, b
    call c_set_edge(c_str(mesh), a, b)
  end subroutine

  subroutine tether_set_mesh_edges(mesh, size, vertices)
    character(len=*), intent(in) :: mesh
    integer(c_int), intent(in) :: size, vertices(*)
    call c_set_edges(c_str(mesh), size, vertices)
  end subroutine

  subroutine tether_set_mesh_triangle(mesh, a, b, c)
    character(len=*), intent(in) :: mesh
    integer(c_int), intent(in) :: a, b, c
    call c_set_triangle(c_str(mesh), a, b, c)
  end subroutine

  subroutine tether_set_mesh_triangles(mesh, size, vertices)
    character(len=*), intent(in) :: mesh
    integer(c_int), intent(in) :: size, vertices(*)
    call c_set_triangles(c_str(mesh), size, vertices)
  end subroutine

  subroutine tether_set_mesh_quad(mesh, a, b, c, d)
    character(len=*), intent(in) :: mesh
    integer(c_int), intent(in) :: a, b, c, d
    call c_set_quad(c_str(mesh), a, b, c, d)
  end subroutine

  subroutine tether_set_mesh_quads(mesh, size, vertices)
    character(len=*), intent(in) :: mesh
    integer(c_int), intent(in) :: size, vertices(*)
    call c_set_quads(c_str(mesh), size, vertices)
  end subroutine

  subroutine tether_set_mesh_tetrahedron(mesh, a, b, c, d)
    character(len=*), intent(in) :: mesh
    integer(c_int), intent(in) :: a, b, c, d
    call c_set_tetrahedron(c_str(mesh), a, b, c, d)
  end subroutine

  subroutine tether_set_mesh_tetrahedra(mesh, size, vertices)
    character(len=*), intent(in) :: mesh
    integer(c_int), intent(in) :: size, vertices(*)
    call c_set_tetrahedra(c_str(mesh), size, vertices)
  end subroutine

  subroutine tether_write_data(mesh, data, size, ids, values)
    character(len=*), intent(in) :: mesh, data
    integer(c_int), intent(in) :: size, ids(*)
    real(c_double), intent(in) :: values(*)
    call c_write_data(c_str(mesh), c_str(data), size, ids, values)
  end subroutine

  subroutine tether_read_data(mesh, data, size, ids, relative_read_time, values)
    character(len=*), intent(in) :: mesh, data
    integer(c_int), intent(in) :: size, ids(*)
    real(c_double), intent(in) :: relative_read_time
    real(c_double), intent(out) :: values(*)
    call c_read_data(c_str(mesh), c_str(data), size, ids, relative_read_time, values)
  end subroutine

  subroutine tether_write_and_map_data(mesh, data, size, coordinates, values)
    character(len=*), intent(in) :: mesh, data
    integer(c_int), intent(in) :: size
    real(c_double), intent(in) :: coordinates(*), values(*)
    call c_write_and_map(c_str(mesh), c_str(data), size, coordinates, values)
  end subroutine

  subroutine tether_map_and_read_data(mesh, data, size, coordinates, relative_read_time, values)
    character(len=*), intent(in) :: mesh, data
    integer(c_int), intent(in) :: size
    real(c_double), intent(in) :: coordinates(*), relative_read_time
    real(c_double), intent(out) :: values(*)
    call c_map_and_read(c_str(mesh), c_str(data), size, coordinates, relative_read_time, values)
  end subroutine

  subroutine tether_set_mesh_access_region(mesh, bounding_box)
    character(len=*), intent(in) :: mesh
    real(c_double), intent(in) :: bounding_box(*)
    call c_access_region(c_str(mesh), bounding_box)
  end subroutine

  subroutine tether_get_mesh_vertex_ids_and_coordinates(mesh, size, ids, coordinates)
    character(len=*), intent(in) :: mesh
    integer(c_int), intent(in) :: size
    integer(c_int), intent(out) :: ids(*)
    real(c_double), intent(out) :: coordinates(*)
    call c_ids_and_coordinates(c_str(mesh), size, ids, coordinates)
  end subroutine

  logical function tether_requires_gradient_data_for(mesh, data)
    character(len=*), intent(in) :: mesh, data
    tether_requires_gradient_data_for = c_requires_gradient(c_str(mesh), c_str(data)) /= 0
  end function

  subroutine tether_write_gradient_data(mesh, data, size, ids, gradients)
    character(len=*), intent(in) :: mesh, data
    integer(c_int), intent(in) :: size, ids(*)
    real(c_double), intent(in) :: gradients(*)
    call c_write_gradient(c_str(mesh), c_str(data), size, ids, gradients)
  end subroutine

  subroutine tether_start_profiling_section(name)
    character(len=*), intent(in) :: name
    call c_start_section(c_str(name))
  end subroutine

  subroutine tether_stop_last_profiling_section()
    call c_stop_section()
  end subroutine

end module tether
