! HexBlocks for Fortran 2003: iso_c_binding interfaces to every function of the C ABI
! (include/hexblocks/hexblocks.h), its enum values as integer(c_int) parameters, and helpers
! that turn the C strings into Fortran strings.
!
!   use hexblocks
!   type(c_ptr) :: ctx
!   integer(c_int) :: st
!   st = hb_create(ctx)
!   st = hb_set_mesh(ctx, num_nodes, xyz, num_tets, tets)   ! xyz(3*n) real(c_double),
!   if (st /= HB_OK) print *, hb_last_error(ctx)            ! tets(4*t) integer(c_int64_t), 0-based
!   call hb_destroy(ctx)
!
! Every C function is bound under its own name, except the six that return a C string
! (const char *): their raw bindings are called hb_status_string_c, hb_last_error_c,
! hb_version_c, hb_stage_name_c, hb_param_name_c and hb_block_method_name_c (they return
! type(c_ptr)), and the plain names hb_status_string, hb_last_error, hb_version,
! hb_stage_name, hb_param_name and hb_block_method_name are
! Fortran functions returning character(:), allocatable (hb_param_name gives "" for an
! unknown key, where C gives NULL).
!
! Context-owned arrays (hb_get_array_*) come back as type(c_ptr) plus a count; view them with
! c_f_pointer(data, array, [count]). They stay valid as the C header says (until the stage
! that produced them, or an earlier one, is re-run, hb_set_mesh, or hb_destroy).
! Node indices are 0-based, as in C.
module hexblocks
  use, intrinsic :: iso_c_binding
  implicit none
  private :: c_string

  ! ------------------------------------------------------------------ version
  integer(c_int), parameter :: HB_VERSION_MAJOR = 0
  integer(c_int), parameter :: HB_VERSION_MINOR = 1
  integer(c_int), parameter :: HB_VERSION_PATCH = 0
  ! The C macro HB_VERSION_NUMBER: Fortran names ignore case, so the parameter cannot share
  ! the name of the function hb_version_number() (the library's number, to compare with it).
  integer(c_int), parameter :: HB_MODULE_VERSION_NUMBER = &
       HB_VERSION_MAJOR * 10000 + HB_VERSION_MINOR * 100 + HB_VERSION_PATCH
  integer(c_int), parameter :: HB_ABI_VERSION = 1

  ! ------------------------------------------------------------------ hb_status
  integer(c_int), parameter :: HB_OK = 0
  integer(c_int), parameter :: HB_ERR_NULL_ARGUMENT = 1
  integer(c_int), parameter :: HB_ERR_INVALID_ARGUMENT = 2
  integer(c_int), parameter :: HB_ERR_UNKNOWN_KEY = 3
  integer(c_int), parameter :: HB_ERR_WRONG_TYPE = 4
  integer(c_int), parameter :: HB_ERR_OUT_OF_RANGE = 5
  integer(c_int), parameter :: HB_ERR_STATE = 6
  integer(c_int), parameter :: HB_ERR_NOT_IMPLEMENTED = 7
  integer(c_int), parameter :: HB_ERR_NO_RESULT = 8
  integer(c_int), parameter :: HB_ERR_OUT_OF_MEMORY = 9
  integer(c_int), parameter :: HB_ERR_CANCELLED = 10
  integer(c_int), parameter :: HB_ERR_MESH_EMPTY = 11
  integer(c_int), parameter :: HB_ERR_MESH_NONFINITE = 12
  integer(c_int), parameter :: HB_ERR_MESH_INDEX = 13
  integer(c_int), parameter :: HB_ERR_MESH_DEGENERATE = 14
  integer(c_int), parameter :: HB_ERR_MESH_NONMANIFOLD = 15
  integer(c_int), parameter :: HB_ERR_CLASSIFICATION = 16
  integer(c_int), parameter :: HB_ERR_SINGULARITY = 17
  integer(c_int), parameter :: HB_ERR_BLOCKS = 18
  integer(c_int), parameter :: HB_ERR_NUMERICAL = 19
  integer(c_int), parameter :: HB_ERR_INTERNAL = 20

  ! ------------------------------------------------------------------ hb_stage
  integer(c_int), parameter :: HB_STAGE_NONE = 0
  integer(c_int), parameter :: HB_STAGE_MESH = 1
  integer(c_int), parameter :: HB_STAGE_FIELD = 2
  integer(c_int), parameter :: HB_STAGE_SMOOTH = 3
  integer(c_int), parameter :: HB_STAGE_GRAPH = 4
  integer(c_int), parameter :: HB_STAGE_BLOCKS = 5

  ! ------------------------------------------------------------------ hb_param
  integer(c_int), parameter :: HB_PARAM_NUM_THREADS = 1
  integer(c_int), parameter :: HB_PARAM_FEATURE_ANGLE = 2
  integer(c_int), parameter :: HB_PARAM_INIT_METHOD = 3
  integer(c_int), parameter :: HB_PARAM_SMOOTH_MAX_ITERATIONS = 4
  integer(c_int), parameter :: HB_PARAM_SMOOTH_TOLERANCE = 5
  integer(c_int), parameter :: HB_PARAM_HEX_SIZE = 6
  integer(c_int), parameter :: HB_PARAM_SMOOTH_VARIABLES = 7
  integer(c_int), parameter :: HB_PARAM_FRONT_RADIUS = 8
  integer(c_int), parameter :: HB_PARAM_RECONNECT_DISTANCE = 9
  integer(c_int), parameter :: HB_PARAM_SURFACES_FIRST = 10
  integer(c_int), parameter :: HB_PARAM_SMOOTH_SURFACE_NODES = 11
  integer(c_int), parameter :: HB_PARAM_INTERVALS_PER_TURN = 12
  integer(c_int), parameter :: HB_PARAM_BLOCK_METHOD = 13

  ! ------------------------------------------------------------------ hb_init_method
  integer(c_int), parameter :: HB_INIT_ADVANCING_FRONT = 0
  integer(c_int), parameter :: HB_INIT_NEAREST_BOUNDARY = 1
  integer(c_int), parameter :: HB_INIT_ADVANCING_FRONT_QUADRATIC = 2

  ! ------------------------------------------------------------------ hb_smooth_variables
  integer(c_int), parameter :: HB_SMOOTH_ABSOLUTE_EULER = 0
  integer(c_int), parameter :: HB_SMOOTH_RELATIVE_EULER = 1

  ! ------------------------------------------------------------------ hb_result
  integer(c_int), parameter :: HB_RESULT_NUM_NODES = 1
  integer(c_int), parameter :: HB_RESULT_NUM_TETS = 2
  integer(c_int), parameter :: HB_RESULT_NUM_EDGES = 3
  integer(c_int), parameter :: HB_RESULT_NUM_BOUNDARY_TRIANGLES = 4
  integer(c_int), parameter :: HB_RESULT_NUM_SURFACES = 5
  integer(c_int), parameter :: HB_RESULT_NUM_CURVES = 6
  integer(c_int), parameter :: HB_RESULT_NUM_CORNERS = 7
  integer(c_int), parameter :: HB_RESULT_NUM_REORIENTED_TETS = 8
  integer(c_int), parameter :: HB_RESULT_NUM_COMPONENTS = 9
  integer(c_int), parameter :: HB_RESULT_MEAN_EDGE_LENGTH = 10
  integer(c_int), parameter :: HB_RESULT_ENERGY_INIT = 11
  integer(c_int), parameter :: HB_RESULT_ENERGY_SMOOTH = 12
  integer(c_int), parameter :: HB_RESULT_SMOOTH_ITERATIONS = 13
  integer(c_int), parameter :: HB_RESULT_NUM_SINGULAR_FACES = 14
  integer(c_int), parameter :: HB_RESULT_NUM_IMPROPER_FACES = 15
  integer(c_int), parameter :: HB_RESULT_NUM_SINGULAR_TETS = 16
  integer(c_int), parameter :: HB_RESULT_NUM_SINGULAR_POINTS = 17
  integer(c_int), parameter :: HB_RESULT_NUM_LINES = 18
  integer(c_int), parameter :: HB_RESULT_NUM_LINES_VALENCE3 = 19
  integer(c_int), parameter :: HB_RESULT_NUM_LINES_VALENCE5 = 20
  integer(c_int), parameter :: HB_RESULT_NUM_DANGLING_ENDS = 21
  integer(c_int), parameter :: HB_RESULT_NUM_BOUNDARY_LINES = 22
  integer(c_int), parameter :: HB_RESULT_NUM_BLOCKS = 23
  integer(c_int), parameter :: HB_RESULT_NUM_HEXES = 24
  integer(c_int), parameter :: HB_RESULT_HEX_MIN_SCALED_JACOBIAN = 25
  integer(c_int), parameter :: HB_RESULT_HEX_MEAN_SCALED_JACOBIAN = 26
  integer(c_int), parameter :: HB_RESULT_SECONDS_FIELD = 27
  integer(c_int), parameter :: HB_RESULT_SECONDS_SMOOTH = 28
  integer(c_int), parameter :: HB_RESULT_SECONDS_GRAPH = 29
  integer(c_int), parameter :: HB_RESULT_SECONDS_BLOCKS = 30
  integer(c_int), parameter :: HB_RESULT_SECONDS_MESH = 31
  integer(c_int), parameter :: HB_RESULT_NUM_BOUNDARY_SINGULAR_POINTS = 32
  integer(c_int), parameter :: HB_RESULT_NUM_IGNORED_LINES = 33
  integer(c_int), parameter :: HB_RESULT_NUM_TURNING_POINTS = 34
  integer(c_int), parameter :: HB_RESULT_NUM_IMPROPER_FACES_IN_POINTS = 35
  integer(c_int), parameter :: HB_RESULT_NUM_BLOCK_FACES = 36
  integer(c_int), parameter :: HB_RESULT_NUM_BLOCK_EDGES = 37
  integer(c_int), parameter :: HB_RESULT_NUM_BLOCK_VERTICES = 38
  integer(c_int), parameter :: HB_RESULT_NUM_REJECTED_BLOCKS = 39
  integer(c_int), parameter :: HB_RESULT_BLOCK_METHOD = 40
  integer(c_int), parameter :: HB_RESULT_NUM_REMOVED_SLIVERS = 50
  integer(c_int), parameter :: HB_RESULT_NUM_VOLUMES = 51

  ! ------------------------------------------------------------------ hb_array
  integer(c_int), parameter :: HB_ARRAY_NODE_KIND = 1
  integer(c_int), parameter :: HB_ARRAY_NODE_NORMAL = 2
  integer(c_int), parameter :: HB_ARRAY_FRAMES = 3
  integer(c_int), parameter :: HB_ARRAY_ENERGY_HISTORY = 4
  integer(c_int), parameter :: HB_ARRAY_SINGULAR_TETS = 5
  integer(c_int), parameter :: HB_ARRAY_POINT_XYZ = 6
  integer(c_int), parameter :: HB_ARRAY_POINT_KIND = 7
  integer(c_int), parameter :: HB_ARRAY_LINE_OFFSETS = 8
  integer(c_int), parameter :: HB_ARRAY_LINE_XYZ = 9
  integer(c_int), parameter :: HB_ARRAY_LINE_VALENCE = 10
  integer(c_int), parameter :: HB_ARRAY_LINE_KIND = 11
  integer(c_int), parameter :: HB_ARRAY_LINE_ENDS = 12
  integer(c_int), parameter :: HB_ARRAY_HEX_NODE_XYZ = 13
  integer(c_int), parameter :: HB_ARRAY_HEX_NODE_CLASS = 14
  integer(c_int), parameter :: HB_ARRAY_HEXES = 15
  integer(c_int), parameter :: HB_ARRAY_HEX_BLOCK = 16
  integer(c_int), parameter :: HB_ARRAY_IMPROPER_FACE_XYZ = 17
  integer(c_int), parameter :: HB_ARRAY_DANGLING_XYZ = 18
  integer(c_int), parameter :: HB_ARRAY_HEX_NODE_ENTITY = 19
  integer(c_int), parameter :: HB_ARRAY_BLOCK_CORNERS = 20
  integer(c_int), parameter :: HB_ARRAY_BLOCK_FACE_CORNERS = 21
  integer(c_int), parameter :: HB_ARRAY_BLOCK_FACE_BLOCKS = 22
  integer(c_int), parameter :: HB_ARRAY_BLOCK_EDGE_CORNERS = 23
  integer(c_int), parameter :: HB_ARRAY_BLOCK_EDGE_OFFSETS = 24
  integer(c_int), parameter :: HB_ARRAY_BLOCK_EDGE_NODES = 25
  integer(c_int), parameter :: HB_ARRAY_BLOCK_VERTICES = 26
  integer(c_int), parameter :: HB_ARRAY_TET_BLOCK = 27
  integer(c_int), parameter :: HB_ARRAY_REJECTED_HEX_NODE_XYZ = 28
  integer(c_int), parameter :: HB_ARRAY_REJECTED_HEXES = 29
  integer(c_int), parameter :: HB_ARRAY_REJECTED_HEX_BLOCK = 30
  integer(c_int), parameter :: HB_ARRAY_REJECTED_BLOCK_CORNERS = 31
  integer(c_int), parameter :: HB_ARRAY_REMOVED_TETS = 40
  integer(c_int), parameter :: HB_ARRAY_HEX_VOLUME = 41

  ! ------------------------------------------------------------------ hb_point_kind
  integer(c_int), parameter :: HB_POINT_INNER = 0
  integer(c_int), parameter :: HB_POINT_BOUNDARY = 1
  integer(c_int), parameter :: HB_POINT_CORNER = 2
  integer(c_int), parameter :: HB_POINT_CURVE = 3

  ! ------------------------------------------------------------------ hb_line_kind
  integer(c_int), parameter :: HB_LINE_INNER = 0
  integer(c_int), parameter :: HB_LINE_BOUNDARY = 1
  integer(c_int), parameter :: HB_LINE_FEATURE = 2

  ! ------------------------------------------------------------------ hb_hex_node_class
  integer(c_int), parameter :: HB_HEX_NODE_BLOCK_INTERIOR = 0
  integer(c_int), parameter :: HB_HEX_NODE_BLOCK_FACE = 1
  integer(c_int), parameter :: HB_HEX_NODE_SURFACE = 2
  integer(c_int), parameter :: HB_HEX_NODE_CURVE = 3
  integer(c_int), parameter :: HB_HEX_NODE_CORNER = 4
  integer(c_int), parameter :: HB_BLOCKS_SWEEP = 1
  integer(c_int), parameter :: HB_BLOCKS_RING = 2
  integer(c_int), parameter :: HB_BLOCKS_GRAPH_CELLS = 3
  integer(c_int), parameter :: HB_BLOCKS_STEPPED = 4
  integer(c_int), parameter :: HB_BLOCKS_POLYCUBE = 5
  integer(c_int), parameter :: HB_BLOCKS_BOUNDARY_POLYCUBE = 6
  integer(c_int), parameter :: HB_BLOCKS_TET_SPLIT = 7

  ! ------------------------------------------------------------------ progress callback
  ! A Fortran callback: a bind(C) function with this interface, passed as c_funloc(f).
  abstract interface
    function hb_progress_fn(user, stage, fraction, message) bind(C) result(stop_it)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: user
      integer(c_int), value :: stage
      real(c_double), value :: fraction
      type(c_ptr), value :: message       ! const char *, may be C_NULL_PTR
      integer(c_int) :: stop_it           ! 0: go on, non-zero: cancel
    end function hb_progress_fn
  end interface

  interface
    ! ---------------------------------------------------------------- status, errors
    function hb_status_string_c(status) bind(C, name="hb_status_string") result(s)
      import :: c_ptr, c_int
      integer(c_int), value :: status
      type(c_ptr) :: s
    end function hb_status_string_c

    function hb_last_error_c(ctx) bind(C, name="hb_last_error") result(s)
      import :: c_ptr
      type(c_ptr), value :: ctx
      type(c_ptr) :: s
    end function hb_last_error_c

    ! ---------------------------------------------------------------- version
    function hb_version_c() bind(C, name="hb_version") result(s)
      import :: c_ptr
      type(c_ptr) :: s
    end function hb_version_c

    function hb_version_number() bind(C, name="hb_version_number") result(v)
      import :: c_int
      integer(c_int) :: v
    end function hb_version_number

    ! ---------------------------------------------------------------- lifecycle
    function hb_create(out) bind(C, name="hb_create") result(status)
      import :: c_ptr, c_int
      type(c_ptr), intent(out) :: out
      integer(c_int) :: status
    end function hb_create

    subroutine hb_destroy(ctx) bind(C, name="hb_destroy")
      import :: c_ptr
      type(c_ptr), value :: ctx
    end subroutine hb_destroy

    ! ---------------------------------------------------------------- stages
    function hb_get_stage(ctx, out) bind(C, name="hb_get_stage") result(status)
      import :: c_ptr, c_int
      type(c_ptr), value :: ctx
      integer(c_int), intent(out) :: out
      integer(c_int) :: status
    end function hb_get_stage

    function hb_stage_name_c(stage) bind(C, name="hb_stage_name") result(s)
      import :: c_ptr, c_int
      integer(c_int), value :: stage
      type(c_ptr) :: s
    end function hb_stage_name_c

    function hb_block_method_name_c(method) bind(C, name="hb_block_method_name") result(s)
      import :: c_ptr, c_int
      integer(c_int), value :: method
      type(c_ptr) :: s
    end function hb_block_method_name_c

    ! ---------------------------------------------------------------- mesh input
    function hb_set_mesh(ctx, num_nodes, xyz, num_tets, tets) bind(C, name="hb_set_mesh") result(status)
      import :: c_ptr, c_int, c_int64_t, c_double
      type(c_ptr), value :: ctx
      integer(c_int64_t), value :: num_nodes
      real(c_double), intent(in) :: xyz(*)
      integer(c_int64_t), value :: num_tets
      integer(c_int64_t), intent(in) :: tets(*)
      integer(c_int) :: status
    end function hb_set_mesh

    function hb_set_node_classification(ctx, dim, tag) bind(C, name="hb_set_node_classification") &
         result(status)
      import :: c_ptr, c_int, c_int32_t
      type(c_ptr), value :: ctx
      integer(c_int32_t), intent(in) :: dim(*), tag(*)
      integer(c_int) :: status
    end function hb_set_node_classification

    function hb_set_boundary_triangles(ctx, num_triangles, tri, surface_tag) &
         bind(C, name="hb_set_boundary_triangles") result(status)
      import :: c_ptr, c_int, c_int32_t, c_int64_t
      type(c_ptr), value :: ctx
      integer(c_int64_t), value :: num_triangles
      integer(c_int64_t), intent(in) :: tri(*)
      integer(c_int32_t), intent(in) :: surface_tag(*)
      integer(c_int) :: status
    end function hb_set_boundary_triangles

    function hb_set_feature_segments(ctx, num_segments, seg, curve_tag) &
         bind(C, name="hb_set_feature_segments") result(status)
      import :: c_ptr, c_int, c_int32_t, c_int64_t
      type(c_ptr), value :: ctx
      integer(c_int64_t), value :: num_segments
      integer(c_int64_t), intent(in) :: seg(*)
      integer(c_int32_t), intent(in) :: curve_tag(*)
      integer(c_int) :: status
    end function hb_set_feature_segments

    function hb_set_tet_volumes(ctx, volume_tag) bind(C, name="hb_set_tet_volumes") result(status)
      import :: c_ptr, c_int, c_int32_t
      type(c_ptr), value :: ctx
      integer(c_int32_t), intent(in) :: volume_tag(*)
      integer(c_int) :: status
    end function hb_set_tet_volumes

    ! ---------------------------------------------------------------- parameters
    function hb_set_param_int(ctx, key, value) bind(C, name="hb_set_param_int") result(status)
      import :: c_ptr, c_int, c_int64_t
      type(c_ptr), value :: ctx
      integer(c_int), value :: key
      integer(c_int64_t), value :: value
      integer(c_int) :: status
    end function hb_set_param_int

    function hb_set_param_double(ctx, key, value) bind(C, name="hb_set_param_double") result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: ctx
      integer(c_int), value :: key
      real(c_double), value :: value
      integer(c_int) :: status
    end function hb_set_param_double

    function hb_get_param_int(ctx, key, value) bind(C, name="hb_get_param_int") result(status)
      import :: c_ptr, c_int, c_int64_t
      type(c_ptr), value :: ctx
      integer(c_int), value :: key
      integer(c_int64_t), intent(out) :: value
      integer(c_int) :: status
    end function hb_get_param_int

    function hb_get_param_double(ctx, key, value) bind(C, name="hb_get_param_double") result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: ctx
      integer(c_int), value :: key
      real(c_double), intent(out) :: value
      integer(c_int) :: status
    end function hb_get_param_double

    function hb_param_name_c(key) bind(C, name="hb_param_name") result(s)
      import :: c_ptr, c_int
      integer(c_int), value :: key
      type(c_ptr) :: s
    end function hb_param_name_c

    ! ---------------------------------------------------------------- progress, cancelling
    function hb_set_progress_callback(ctx, fn, user) bind(C, name="hb_set_progress_callback") &
         result(status)
      import :: c_ptr, c_funptr, c_int
      type(c_ptr), value :: ctx
      type(c_funptr), value :: fn          ! c_funloc of an hb_progress_fn, or C_NULL_FUNPTR
      type(c_ptr), value :: user
      integer(c_int) :: status
    end function hb_set_progress_callback

    ! ---------------------------------------------------------------- the stages
    function hb_init_field(ctx) bind(C, name="hb_init_field") result(status)
      import :: c_ptr, c_int
      type(c_ptr), value :: ctx
      integer(c_int) :: status
    end function hb_init_field

    function hb_smooth(ctx) bind(C, name="hb_smooth") result(status)
      import :: c_ptr, c_int
      type(c_ptr), value :: ctx
      integer(c_int) :: status
    end function hb_smooth

    function hb_extract_graph(ctx) bind(C, name="hb_extract_graph") result(status)
      import :: c_ptr, c_int
      type(c_ptr), value :: ctx
      integer(c_int) :: status
    end function hb_extract_graph

    function hb_mesh_blocks(ctx) bind(C, name="hb_mesh_blocks") result(status)
      import :: c_ptr, c_int
      type(c_ptr), value :: ctx
      integer(c_int) :: status
    end function hb_mesh_blocks

    function hb_refit_hex_nodes(ctx, xyz) bind(C, name="hb_refit_hex_nodes") result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: ctx
      real(c_double), intent(in) :: xyz(*)
      integer(c_int) :: status
    end function hb_refit_hex_nodes

    ! ---------------------------------------------------------------- results
    function hb_get_result_int(ctx, key, value) bind(C, name="hb_get_result_int") result(status)
      import :: c_ptr, c_int, c_int64_t
      type(c_ptr), value :: ctx
      integer(c_int), value :: key
      integer(c_int64_t), intent(out) :: value
      integer(c_int) :: status
    end function hb_get_result_int

    function hb_get_result_double(ctx, key, value) bind(C, name="hb_get_result_double") result(status)
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: ctx
      integer(c_int), value :: key
      real(c_double), intent(out) :: value
      integer(c_int) :: status
    end function hb_get_result_double

    ! data: a C pointer to count values owned by the context (c_f_pointer to view them)
    function hb_get_array_double(ctx, key, data, count) bind(C, name="hb_get_array_double") result(status)
      import :: c_ptr, c_int, c_int64_t
      type(c_ptr), value :: ctx
      integer(c_int), value :: key
      type(c_ptr), intent(out) :: data
      integer(c_int64_t), intent(out) :: count
      integer(c_int) :: status
    end function hb_get_array_double

    function hb_get_array_int32(ctx, key, data, count) bind(C, name="hb_get_array_int32") result(status)
      import :: c_ptr, c_int, c_int64_t
      type(c_ptr), value :: ctx
      integer(c_int), value :: key
      type(c_ptr), intent(out) :: data
      integer(c_int64_t), intent(out) :: count
      integer(c_int) :: status
    end function hb_get_array_int32

    function hb_get_array_int64(ctx, key, data, count) bind(C, name="hb_get_array_int64") result(status)
      import :: c_ptr, c_int, c_int64_t
      type(c_ptr), value :: ctx
      integer(c_int), value :: key
      type(c_ptr), intent(out) :: data
      integer(c_int64_t), intent(out) :: count
      integer(c_int) :: status
    end function hb_get_array_int64
  end interface

  interface
    ! strlen from the C library, for c_string
    function hb_c_strlen(s) bind(C, name="strlen") result(n)
      import :: c_ptr, c_size_t
      type(c_ptr), value :: s
      integer(c_size_t) :: n
    end function hb_c_strlen
  end interface
  private :: hb_c_strlen

contains

  ! A NUL-terminated C string as a Fortran string ("" for C_NULL_PTR).
  function c_string(p) result(s)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: s
    character(kind=c_char), pointer :: chars(:)
    integer :: n, i
    if (.not. c_associated(p)) then
      s = ''
      return
    end if
    n = int(hb_c_strlen(p))
    call c_f_pointer(p, chars, [n])
    allocate(character(len=n) :: s)
    do i = 1, n
      s(i:i) = chars(i)
    end do
  end function c_string

  ! Constant English description of a status.
  function hb_status_string(status) result(s)
    integer(c_int), intent(in) :: status
    character(len=:), allocatable :: s
    s = c_string(hb_status_string_c(status))
  end function hb_status_string

  ! The specific message of the last failed call on ctx ("" after a success).
  function hb_last_error(ctx) result(s)
    type(c_ptr), intent(in) :: ctx
    character(len=:), allocatable :: s
    s = c_string(hb_last_error_c(ctx))
  end function hb_last_error

  ! "MAJOR.MINOR.PATCH" of the library.
  function hb_version() result(s)
    character(len=:), allocatable :: s
    s = c_string(hb_version_c())
  end function hb_version

  ! "field", "smooth", ...
  function hb_stage_name(stage) result(s)
    integer(c_int), intent(in) :: stage
    character(len=:), allocatable :: s
    s = c_string(hb_stage_name_c(stage))
  end function hb_stage_name

  ! "sweep", "ring", ..., "boundary polycube", "tet split" (HB_RESULT_BLOCK_METHOD); "unknown" otherwise.
  function hb_block_method_name(method) result(s)
    integer(c_int), intent(in) :: method
    character(len=:), allocatable :: s
    s = c_string(hb_block_method_name_c(method))
  end function hb_block_method_name

  ! "num_threads", ...; "" for an unknown key.
  function hb_param_name(key) result(s)
    integer(c_int), intent(in) :: key
    character(len=:), allocatable :: s
    s = c_string(hb_param_name_c(key))
  end function hb_param_name

end module hexblocks
