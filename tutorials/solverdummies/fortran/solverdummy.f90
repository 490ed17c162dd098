! solverdummy-fortran CONFIG PARTICIPANT [VERTICES] — the solverdummy protocol in Fortran through
! Tether's Fortran module (adapters/fortran). It couples with the C++ and C solverdummies over the
! same configuration: each side writes what it read plus one. Serial (one process per side).
program solverdummy
  use, intrinsic :: iso_c_binding, only: c_int, c_double
  use tether
  implicit none
  character(len=512) :: config, name, argument, mesh, write_name, read_name
  integer(c_int) :: vertices, dimensions, data_dimensions, v, d, i
  integer :: time_windows, solver_calls, checkpoint_reads, status
  real(c_double), allocatable :: positions(:), read_values(:), write_values(:)
  integer(c_int), allocatable :: ids(:)
  real(c_double) :: dt

  if (command_argument_count() < 2 .or. command_argument_count() > 3) then
    write (0, '(a)') 'usage: solverdummy-fortran CONFIG SolverOne|SolverTwo [VERTICES]'
    stop 2
  end if
  call get_command_argument(1, config)
  call get_command_argument(2, name)
  vertices = 3
  if (command_argument_count() == 3) then
    call get_command_argument(3, argument)
    read (argument, *, iostat=status) vertices
    if (status /= 0 .or. vertices < 1) then
      write (0, '(3a)') "solverdummy-fortran: VERTICES must be a positive number, not '", &
        trim(argument), "'"
      stop 2
    end if
  end if
  if (trim(name) == 'SolverOne') then
    mesh = 'SolverOne-Mesh'; write_name = 'Data-One'; read_name = 'Data-Two'
  else
    mesh = 'SolverTwo-Mesh'; write_name = 'Data-Two'; read_name = 'Data-One'
  end if

  call tether_create_participant(name, config, 0_c_int, 1_c_int)
  dimensions = tether_get_mesh_dimensions(mesh)
  allocate (positions(vertices*dimensions), ids(vertices))
  do v = 0, vertices - 1
    do d = 1, dimensions
      positions(v*dimensions + d) = v
    end do
  end do
  call tether_set_mesh_vertices(mesh, vertices, positions, ids)

  data_dimensions = tether_get_data_dimensions(mesh, write_name)
  if (tether_get_data_dimensions(mesh, read_name) /= data_dimensions) then
    write (0, '(5a)') 'solverdummy-fortran: ', trim(write_name), ' and ', trim(read_name), &
      ' must have the same dimensions (the dummy writes what it read plus one)'
    stop 1
  end if
  allocate (read_values(vertices*data_dimensions), write_values(vertices*data_dimensions))
  read_values = 0
  do i = 0, vertices*data_dimensions - 1
    write_values(i + 1) = i/data_dimensions
  end do

  if (tether_requires_initial_data()) &
    call tether_write_data(mesh, write_name, vertices, ids, write_values)
  call tether_initialize()

  time_windows = 0; solver_calls = 0; checkpoint_reads = 0
  do while (tether_is_coupling_ongoing())
    if (tether_requires_writing_checkpoint()) &
      write (*, '(2a)') trim(name), ': writing iteration checkpoint'
    dt = tether_get_max_time_step_size()
    call tether_read_data(mesh, read_name, vertices, ids, dt, read_values)
    write_values = read_values + 1
    call tether_write_data(mesh, write_name, vertices, ids, write_values)
    call tether_advance(dt)
    solver_calls = solver_calls + 1
    if (tether_requires_reading_checkpoint()) then
      checkpoint_reads = checkpoint_reads + 1
      write (*, '(2a)') trim(name), ': reading iteration checkpoint'
    else if (tether_is_time_window_complete()) then
      time_windows = time_windows + 1
      write (*, '(2a)') trim(name), ': advancing in time'
    end if
  end do
  call tether_finalize()

  write (*, '(a,": ",i0," time windows, ",i0," solver calls, ",i0, &
    & " repeated iterations; last values read:")', advance='no') &
    trim(name), time_windows, solver_calls, checkpoint_reads
  do i = 1, size(read_values)
    if (abs(read_values(i) - nint(read_values(i))) < 1e-12_c_double) then
      write (*, '(" ",i0)', advance='no') nint(read_values(i))
    else
      write (*, '(" ",g0)', advance='no') read_values(i)
    end if
  end do
  write (*, '()')
end program solverdummy
