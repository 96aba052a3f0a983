! The C ABI from Fortran 2003 through the hexblocks module (CTest test fortran_abi).
! A 2x2x2 grid of cubes (27 nodes), each split into 6 tets (48 tets), through create, set_mesh,
! parameters, init_field, smooth, the frames read with c_f_pointer, and destroy. Any failed
! check prints what failed and ends with stop 1.
module test_fortran_callbacks
  use, intrinsic :: iso_c_binding
  implicit none
contains
  ! A progress callback (interface hb_progress_fn): counts its calls in *user and cancels.
  function cancel_at_once(user, stage, fraction, message) bind(C) result(stop_it)
    type(c_ptr), value :: user
    integer(c_int), value :: stage
    real(c_double), value :: fraction
    type(c_ptr), value :: message
    integer(c_int) :: stop_it
    integer(c_int), pointer :: calls
    call c_f_pointer(user, calls)
    calls = calls + 1
    if (stage < 0 .or. fraction < 0.0_c_double .or. fraction > 1.0_c_double) calls = calls + 1000
    if (c_associated(message)) continue
    stop_it = 1
  end function cancel_at_once
end module test_fortran_callbacks

program test_fortran
  use, intrinsic :: iso_c_binding
  use hexblocks
  use test_fortran_callbacks
  implicit none

  integer, parameter :: n = 2                       ! cubes per side
  integer, parameter :: nn = (n + 1)**3, nt = 6 * n**3
  type(c_ptr) :: ctx, data
  real(c_double) :: xyz(3 * nn), dv
  integer(c_int64_t) :: tets(4 * nt), iv, cnt
  integer(c_int) :: stage
  real(c_double), pointer :: frames(:)
  integer(c_int32_t), pointer :: node_kind(:)
  integer :: failures, v
  integer(c_int), target :: calls
  character(len=32) :: expect_version

  failures = 0
  call make_grid()

  ! ---------------------------------------------------------------- version, names
  write (expect_version, '(i0,".",i0,".",i0)') HB_VERSION_MAJOR, HB_VERSION_MINOR, HB_VERSION_PATCH
  call check(hb_version() == trim(expect_version), 'hb_version() = "' // hb_version() // '"')
  call check(hb_version_number() == HB_MODULE_VERSION_NUMBER, 'hb_version_number')
  call check(len(hb_status_string(HB_ERR_MESH_EMPTY)) > 0, 'hb_status_string non-empty')
  call check(hb_status_string(HB_OK) /= hb_status_string(HB_ERR_INTERNAL), 'distinct status strings')
  call check(hb_stage_name(HB_STAGE_FIELD) == 'field', 'hb_stage_name(HB_STAGE_FIELD)')
  call check(hb_param_name(HB_PARAM_NUM_THREADS) == 'num_threads', 'hb_param_name(num_threads)')
  call check(hb_param_name(999_c_int) == '', 'hb_param_name(unknown) is ""')
  call check(len(hb_last_error(c_null_ptr)) > 0, 'hb_last_error(NULL) is a message')

  ! ---------------------------------------------------------------- create
  call expect(hb_create(ctx), HB_OK, 'hb_create')
  call check(c_associated(ctx), 'hb_create gives a context')
  call expect(hb_get_stage(ctx, stage), HB_OK, 'hb_get_stage')
  call check(stage == HB_STAGE_NONE, 'stage none after hb_create')
  call check(hb_last_error(ctx) == '', 'no error after hb_create')
  call expect(hb_init_field(ctx), HB_ERR_STATE, 'hb_init_field before a mesh')
  call check(len(hb_last_error(ctx)) > 0, 'hb_last_error after HB_ERR_STATE')

  ! ---------------------------------------------------------------- parameters
  call expect(hb_get_param_int(ctx, HB_PARAM_NUM_THREADS, iv), HB_OK, 'get num_threads')
  call check(iv == 0, 'num_threads default 0')
  call expect(hb_get_param_double(ctx, HB_PARAM_FEATURE_ANGLE, dv), HB_OK, 'get feature_angle')
  call check(abs(dv - 30.0_c_double) < 1.0e-12_c_double, 'feature_angle default 30')
  call expect(hb_get_param_int(ctx, HB_PARAM_SMOOTH_MAX_ITERATIONS, iv), HB_OK, 'get smooth_max_iterations')
  call check(iv == 200, 'smooth_max_iterations default 200')
  call expect(hb_set_param_int(ctx, HB_PARAM_NUM_THREADS, 2_c_int64_t), HB_OK, 'set num_threads 2')
  call expect(hb_get_param_int(ctx, HB_PARAM_NUM_THREADS, iv), HB_OK, 'get num_threads')
  call check(iv == 2, 'num_threads read back')
  call expect(hb_set_param_double(ctx, HB_PARAM_FEATURE_ANGLE, 40.0_c_double), HB_OK, 'set feature_angle')
  call expect(hb_get_param_double(ctx, HB_PARAM_FEATURE_ANGLE, dv), HB_OK, 'get feature_angle')
  call check(abs(dv - 40.0_c_double) < 1.0e-12_c_double, 'feature_angle read back')
  call expect(hb_set_param_double(ctx, HB_PARAM_FEATURE_ANGLE, 180.0_c_double), HB_ERR_OUT_OF_RANGE, &
       'feature_angle 180')
  call check(index(hb_last_error(ctx), 'feature_angle') > 0, &
       'hb_last_error names the parameter: "' // hb_last_error(ctx) // '"')
  call expect(hb_set_param_int(ctx, HB_PARAM_FEATURE_ANGLE, 30_c_int64_t), HB_ERR_WRONG_TYPE, &
       'feature_angle as an int')
  call expect(hb_get_param_double(ctx, HB_PARAM_NUM_THREADS, dv), HB_ERR_WRONG_TYPE, 'num_threads as a double')
  call expect(hb_set_param_int(ctx, 77_c_int, 1_c_int64_t), HB_ERR_UNKNOWN_KEY, 'unknown key')
  call check(hb_param_name(HB_PARAM_INTERVALS_PER_TURN) == 'intervals_per_turn', 'hb_param_name(intervals_per_turn)')
  call expect(hb_get_param_int(ctx, HB_PARAM_INTERVALS_PER_TURN, iv), HB_OK, 'get intervals_per_turn')
  call check(iv == 48, 'intervals_per_turn default 48')
  call expect(hb_set_param_int(ctx, HB_PARAM_INTERVALS_PER_TURN, 1001_c_int64_t), HB_ERR_OUT_OF_RANGE, &
       'intervals_per_turn 1001')
  call expect(hb_set_param_int(ctx, HB_PARAM_INTERVALS_PER_TURN, 0_c_int64_t), HB_OK, 'set intervals_per_turn 0')
  call expect(hb_get_param_int(ctx, HB_PARAM_INTERVALS_PER_TURN, iv), HB_OK, 'get intervals_per_turn')
  call check(iv == 0, 'intervals_per_turn read back')
  call check(hb_param_name(HB_PARAM_BLOCK_METHOD) == 'block_method', 'hb_param_name(block_method)')
  call expect(hb_get_param_int(ctx, HB_PARAM_BLOCK_METHOD, iv), HB_OK, 'get block_method')
  call check(iv == 0, 'block_method default 0 (auto)')
  call expect(hb_set_param_int(ctx, HB_PARAM_BLOCK_METHOD, int(HB_BLOCKS_STEPPED, c_int64_t)), HB_OK, &
       'set block_method stepped')
  call expect(hb_get_param_int(ctx, HB_PARAM_BLOCK_METHOD, iv), HB_OK, 'get block_method')
  call check(iv == HB_BLOCKS_STEPPED, 'block_method read back')
  call expect(hb_set_param_int(ctx, HB_PARAM_BLOCK_METHOD, 0_c_int64_t), HB_OK, 'set block_method auto')
  call expect(hb_set_param_int(ctx, HB_PARAM_SMOOTH_MAX_ITERATIONS, 50_c_int64_t), HB_OK, 'set iterations')

  ! ---------------------------------------------------------------- mesh
  call expect(hb_set_mesh(ctx, 0_c_int64_t, xyz, 0_c_int64_t, tets), HB_ERR_MESH_EMPTY, 'empty mesh')
  call expect(hb_set_mesh(ctx, int(nn, c_int64_t), xyz, int(nt, c_int64_t), tets), HB_OK, 'hb_set_mesh')
  call expect(hb_get_stage(ctx, stage), HB_OK, 'hb_get_stage')
  call check(stage == HB_STAGE_MESH, 'stage mesh')
  call expect(hb_get_result_int(ctx, HB_RESULT_NUM_NODES, iv), HB_OK, 'num_nodes')
  call check(iv == nn, 'num_nodes = 27')
  call expect(hb_get_result_int(ctx, HB_RESULT_NUM_TETS, iv), HB_OK, 'num_tets')
  call check(iv == nt, 'num_tets = 48')
  call expect(hb_get_result_int(ctx, HB_RESULT_NUM_REORIENTED_TETS, iv), HB_OK, 'num_reoriented_tets')
  call check(iv == 0, 'no tet reoriented')
  call expect(hb_get_result_double(ctx, HB_RESULT_MEAN_EDGE_LENGTH, dv), HB_OK, 'mean_edge_length')
  call check(dv > 0.4_c_double .and. dv < 1.0_c_double, 'mean edge length in (0.4, 1)')
  call expect(hb_get_result_double(ctx, HB_RESULT_NUM_NODES, dv), HB_ERR_WRONG_TYPE, 'num_nodes as a double')
  call expect(hb_get_result_double(ctx, HB_RESULT_ENERGY_INIT, dv), HB_ERR_NO_RESULT, 'energy before the field')
  call expect(hb_get_array_double(ctx, HB_ARRAY_FRAMES, data, cnt), HB_ERR_NO_RESULT, 'frames before the field')

  call expect(hb_get_array_int32(ctx, HB_ARRAY_NODE_KIND, data, cnt), HB_OK, 'node kinds')
  call check(cnt == nn, 'node kind count')
  call c_f_pointer(data, node_kind, [cnt])
  call check(count_kind(3) == 8, '8 corner nodes')
  call check(count_kind(0) == 1, '1 inner node')

  ! ---------------------------------------------------------------- field
  call expect(hb_init_field(ctx), HB_OK, 'hb_init_field')
  call expect(hb_get_stage(ctx, stage), HB_OK, 'hb_get_stage')
  call check(stage == HB_STAGE_FIELD, 'stage field')
  call expect(hb_get_array_double(ctx, HB_ARRAY_FRAMES, data, cnt), HB_OK, 'HB_ARRAY_FRAMES')
  call check(cnt == 4 * nn, 'frames: 4 values per node')
  call check(c_associated(data), 'frames pointer')
  if (c_associated(data) .and. cnt == 4 * nn) then
    call c_f_pointer(data, frames, [cnt])
    do v = 0, nn - 1
      call check(abs(sqrt(sum(frames(4 * v + 1:4 * v + 4)**2)) - 1.0_c_double) < 1.0e-9_c_double, 'unit quaternion')
    end do
  end if
  call expect(hb_get_array_int32(ctx, HB_ARRAY_FRAMES, data, cnt), HB_ERR_WRONG_TYPE, 'frames as int32')
  call expect(hb_get_result_double(ctx, HB_RESULT_ENERGY_INIT, dv), HB_OK, 'energy_init')
  call check(dv >= 0.0_c_double, 'energy_init >= 0')

  ! ---------------------------------------------------------------- smooth
  call expect(hb_smooth(ctx), HB_OK, 'hb_smooth')
  call expect(hb_get_result_int(ctx, HB_RESULT_SMOOTH_ITERATIONS, iv), HB_OK, 'smooth iterations')
  call check(iv >= 0 .and. iv <= 50, 'iterations within the limit')
  call expect(hb_get_array_double(ctx, HB_ARRAY_ENERGY_HISTORY, data, cnt), HB_OK, 'energy history')
  call check(cnt == iv + 1, 'energy history: iterations + 1 values')
  call expect(hb_init_field(ctx), HB_OK, 'hb_init_field again')
  call expect(hb_get_result_double(ctx, HB_RESULT_ENERGY_SMOOTH, dv), HB_ERR_NO_RESULT, &
       'smoothing discarded by re-running the field')

  ! ---------------------------------------------------------------- cancelling
  calls = 0
  call expect(hb_set_progress_callback(ctx, c_funloc(cancel_at_once), c_loc(calls)), HB_OK, 'set callback')
  call expect(hb_smooth(ctx), HB_ERR_CANCELLED, 'hb_smooth cancelled by the callback')
  call check(calls == 1, 'the callback was called once')
  call expect(hb_get_stage(ctx, stage), HB_OK, 'hb_get_stage')
  call check(stage == HB_STAGE_FIELD, 'the field stays after a cancelled smoothing')
  call expect(hb_set_progress_callback(ctx, c_null_funptr, c_null_ptr), HB_OK, 'remove callback')
  call expect(hb_smooth(ctx), HB_OK, 'hb_smooth after the cancel')

  ! ---------------------------------------------------------------- destroy
  call hb_destroy(ctx)
  call hb_destroy(c_null_ptr)

  if (failures > 0) then
    print '(i0," check(s) failed")', failures
    stop 1
  end if
  print '(a)', 'fortran_abi: all checks passed (HexBlocks ' // hb_version() // ')'

contains

  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (.not. ok) then
      failures = failures + 1
      print '("FAILED: ",a)', what
    end if
  end subroutine check

  subroutine expect(got, want, what)
    integer(c_int), intent(in) :: got, want
    character(len=*), intent(in) :: what
    if (got /= want) then
      failures = failures + 1
      print '("FAILED: ",a,": status ",i0," (",a,"), expected ",i0," (",a,") -- ",a)', what, got, &
           hb_status_string(got), want, hb_status_string(want), hb_last_error(ctx)
    end if
  end subroutine expect

  integer function count_kind(k)
    integer, intent(in) :: k
    count_kind = count(node_kind == k)
  end function count_kind

  ! The Freudenthal split of each cube: 6 tets along the diagonal 000 -> 111, positive volume.
  subroutine make_grid()
    integer :: i, j, k, p, t, c(3), q
    integer, parameter :: perm(3, 6) = reshape([1, 2, 3, 1, 3, 2, 2, 1, 3, 2, 3, 1, 3, 1, 2, 3, 2, 1], [3, 6])
    integer(c_int64_t) :: tet(4), s
    do k = 0, n
      do j = 0, n
        do i = 0, n
          xyz(3 * node(i, j, k) + 1:3 * node(i, j, k) + 3) = [real(i, c_double), real(j, c_double), &
               real(k, c_double)] / real(n, c_double)
        end do
      end do
    end do
    t = 0
    do k = 0, n - 1
      do j = 0, n - 1
        do i = 0, n - 1
          do p = 1, 6
            c = 0
            tet(1) = node(i, j, k)
            do q = 1, 2
              c(perm(q, p)) = 1
              tet(q + 1) = node(i + c(1), j + c(2), k + c(3))
            end do
            tet(4) = node(i + 1, j + 1, k + 1)
            if (six_volume(tet) < 0) then
              s = tet(1)
              tet(1) = tet(2)
              tet(2) = s
            end if
            tets(4 * t + 1:4 * t + 4) = tet
            t = t + 1
          end do
        end do
      end do
    end do
  end subroutine make_grid

  integer(c_int64_t) function node(i, j, k)
    integer, intent(in) :: i, j, k
    node = int(i + (n + 1) * (j + (n + 1) * k), c_int64_t)
  end function node

  real(c_double) function six_volume(tet)
    integer(c_int64_t), intent(in) :: tet(4)
    real(c_double) :: a(3), u(3), w(3), z(3)
    a = xyz(3 * tet(1) + 1:3 * tet(1) + 3)
    u = xyz(3 * tet(2) + 1:3 * tet(2) + 3) - a
    w = xyz(3 * tet(3) + 1:3 * tet(3) + 3) - a
    z = xyz(3 * tet(4) + 1:3 * tet(4) + 3) - a
    six_volume = u(1) * (w(2) * z(3) - w(3) * z(2)) - u(2) * (w(1) * z(3) - w(3) * z(1)) + &
         u(3) * (w(1) * z(2) - w(2) * z(1))
  end function six_volume

end program test_fortran
