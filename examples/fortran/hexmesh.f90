! hexmesh (Fortran): the whole HexBlocks pipeline through the Fortran 2003 module `hexblocks`.
!
!   hexmesh_f input.msh output.msh
!
! The same program as examples/c/hexmesh.c: reads a tetrahedral mesh from a Gmsh MSH 4.1 ASCII
! file (gmsh -3 box.geo -format msh41 -o box.msh), runs hb_set_mesh, hb_init_field, hb_smooth,
! hb_extract_graph and hb_mesh_blocks, prints sizes, energies and singular lines, and writes the
! hexahedra as a MSH 4.1 ASCII file (element type 5, one volume entity).
!
! The reader (module hexmesh_msh) reads only what the C example reads:
!   - MSH 4.1 ASCII only ("4.1 0 8"); other versions and binary files are rejected;
!   - the $Nodes and $Elements sections; every other section is skipped up to its $End line;
!   - node tags must lie in minNodeTag..maxNodeTag of the $Nodes header (as Gmsh writes them);
!     parametric coordinates are ignored;
!   - only 4-node tetrahedra (type 4) are kept; points, lines and triangles are skipped; any
!     other volume element (second-order tets, hexes, ...) is an error;
!   - nodes no tetrahedron uses are dropped; lines are at most 1024 characters.
!
! Exit status: 0 on success, and also when hb_mesh_blocks answers HB_ERR_NOT_IMPLEMENTED (the
! domain needs singularities this build cannot mesh yet): then it says so and writes nothing;
! 1 on any other error. Node indices passed to and read from the library are 0-based.
module hexmesh_msh
  use, intrinsic :: iso_c_binding
  implicit none
  private
  public :: read_msh41, write_msh41
  integer, parameter :: line_len = 1024

contains

  ! Reads the tet mesh of path: xyz(3*num_nodes), tets(4*num_tets) 0-based. ok is .false. (after
  ! a message on the standard output) when the file cannot be read.
  subroutine read_msh41(path, xyz, tets, ok)
    character(len=*), intent(in) :: path
    real(c_double), allocatable, intent(out) :: xyz(:)
    integer(c_int64_t), allocatable, intent(out) :: tets(:)
    logical, intent(out) :: ok
    integer, parameter :: u = 21
    character(len=line_len) :: line, inner
    character(len=16) :: version
    integer :: ios, file_type, data_size
    integer(c_int64_t) :: nblocks, nnodes, min_tag, max_tag, ntets, b, i, k, nb, nused
    integer(c_int64_t) :: dim, entity, etype, tag, e(5), first
    integer(c_int64_t), allocatable :: block_tags(:), slot(:), new_index(:), tet_tags(:), grown(:)
    real(c_double), allocatable :: all_xyz(:)
    real(c_double) :: p(3)
    logical :: seen_format, seen_nodes, seen_elements

    ok = .false.
    seen_format = .false.
    seen_nodes = .false.
    seen_elements = .false.
    ntets = 0
    nnodes = 0
    min_tag = 1
    max_tag = 0
    open (unit=u, file=path, status='old', action='read', iostat=ios)
    if (ios /= 0) then
      print '(a)', trim(path) // ': cannot open'
      return
    end if
    allocate (tet_tags(0), slot(0))
    do
      read (u, '(a)', iostat=ios) line
      if (ios /= 0) exit
      if (len_trim(line) == 0) cycle
      if (.not. seen_format .and. trim(line) /= '$MeshFormat') then
        print '(a)', trim(path) // ': not a Gmsh MSH file (no $MeshFormat first)'
        goto 9
      end if
      select case (trim(line))
      case ('$MeshFormat')
        read (u, '(a)', iostat=ios) line
        if (ios == 0) read (line, *, iostat=ios) version, file_type, data_size
        if (ios /= 0) goto 8
        if (trim(version) /= '4.1') then
          print '(a)', trim(path) // ': MSH version ' // trim(version) // &
               ': only MSH 4.1 ASCII is read (gmsh -format msh41)'
          goto 9
        end if
        if (file_type /= 0) then
          print '(a)', trim(path) // ': binary MSH file: only MSH 4.1 ASCII is read'
          goto 9
        end if
        read (u, '(a)', iostat=ios) line
        if (ios /= 0 .or. trim(line) /= '$EndMeshFormat') goto 8
        seen_format = .true.

      case ('$Nodes')
        ! numEntityBlocks numNodes minNodeTag maxNodeTag; per block: entityDim entityTag
        ! parametric numNodesInBlock, the tags (one a line), then the coordinates (one a line)
        if (seen_nodes) goto 8
        read (u, '(a)', iostat=ios) line
        if (ios == 0) read (line, *, iostat=ios) nblocks, nnodes, min_tag, max_tag
        if (ios /= 0 .or. nnodes < 0 .or. (nnodes > 0 .and. min_tag < 1)) goto 8
        if (nnodes > 0 .and. max_tag - min_tag + 1 > 4 * nnodes + 1024) then
          print '(a)', trim(path) // ': node tags too sparse for this small reader'
          goto 9
        end if
        deallocate (slot)
        allocate (all_xyz(3 * nnodes), slot(min_tag:max(max_tag, min_tag)))
        slot = -1                                ! node tag -> 0-based position in all_xyz
        first = 0
        do b = 1, nblocks
          read (u, '(a)', iostat=ios) line
          if (ios == 0) read (line, *, iostat=ios) dim, entity, k, nb
          if (ios /= 0 .or. nb < 0 .or. first + nb > nnodes) goto 8
          allocate (block_tags(nb))
          do i = 1, nb
            read (u, '(a)', iostat=ios) line
            if (ios == 0) read (line, *, iostat=ios) block_tags(i)
            if (ios /= 0) goto 8
            if (block_tags(i) < min_tag .or. block_tags(i) > max_tag) goto 8
            if (slot(block_tags(i)) >= 0) goto 8  ! a tag twice
            slot(block_tags(i)) = first + i - 1
          end do
          do i = 1, nb
            read (u, '(a)', iostat=ios) line
            if (ios == 0) read (line, *, iostat=ios) p          ! u, v, w after x, y, z: ignored
            if (ios /= 0) goto 8
            all_xyz(3 * (first + i - 1) + 1:3 * (first + i)) = p
          end do
          deallocate (block_tags)
          first = first + nb
        end do
        if (first /= nnodes) goto 8
        read (u, '(a)', iostat=ios) line
        if (ios /= 0 .or. trim(line) /= '$EndNodes') goto 8
        seen_nodes = .true.

      case ('$Elements')
        ! numEntityBlocks numElements minTag maxTag; per block: entityDim entityTag
        ! elementType numElementsInBlock, then one element a line: tag node tags
        read (u, '(a)', iostat=ios) line
        if (ios == 0) read (line, *, iostat=ios) nblocks
        if (ios /= 0) goto 8
        do b = 1, nblocks
          read (u, '(a)', iostat=ios) line
          if (ios == 0) read (line, *, iostat=ios) dim, entity, etype, nb
          if (ios /= 0 .or. nb < 0) goto 8
          if (etype == 4) then
            if (4 * (ntets + nb) > size(tet_tags, kind=c_int64_t)) then
              allocate (grown(8 * (ntets + nb)))
              grown(1:4 * ntets) = tet_tags(1:4 * ntets)
              call move_alloc(grown, tet_tags)
            end if
            do i = 1, nb
              read (u, '(a)', iostat=ios) line
              if (ios == 0) read (line, *, iostat=ios) e
              if (ios /= 0) goto 8
              tet_tags(4 * ntets + 1:4 * ntets + 4) = e(2:5)
              ntets = ntets + 1
            end do
          else if (dim == 3) then
            print '(a,i0,a)', trim(path) // ': volume elements of type ', etype, &
                 ': only 4-node tetrahedra (type 4) are read'
            goto 9
          else
            do i = 1, nb                        ! points, lines, triangles: skipped
              read (u, '(a)', iostat=ios) line
              if (ios /= 0) goto 8
            end do
          end if
        end do
        read (u, '(a)', iostat=ios) line
        if (ios /= 0 .or. trim(line) /= '$EndElements') goto 8
        seen_elements = .true.

      case default                              ! any other section: up to its $End line
        if (line(1:1) /= '$') goto 8
        do
          read (u, '(a)', iostat=ios) inner
          if (ios /= 0) goto 8
          if (trim(inner) == '$End' // trim(line(2:))) exit
        end do
      end select
    end do
    if (.not. (seen_format .and. seen_nodes .and. seen_elements)) then
      print '(a)', trim(path) // ': no $MeshFormat, $Nodes or $Elements section'
      goto 9
    end if
    if (ntets == 0) then
      print '(a)', trim(path) // ': no tetrahedron (type 4): mesh the volume (gmsh -3)'
      goto 9
    end if

    ! node tags -> 0-based indices of the nodes the tets use, in file order
    allocate (new_index(0:nnodes - 1), tets(4 * ntets))
    new_index = -1
    nused = 0
    do i = 1, 4 * ntets
      tag = tet_tags(i)
      if (tag < min_tag .or. tag > max_tag) goto 7
      k = slot(tag)
      if (k < 0) goto 7
      if (new_index(k) < 0) then
        new_index(k) = nused
        nused = nused + 1
      end if
      tets(i) = new_index(k)
    end do
    allocate (xyz(3 * nused))
    do k = 0, nnodes - 1
      if (new_index(k) >= 0) xyz(3 * new_index(k) + 1:3 * new_index(k) + 3) = all_xyz(3 * k + 1:3 * k + 3)
    end do
    ok = .true.
    goto 9
7   print '(a,i0,a)', trim(path) // ': a tetrahedron uses node ', tag, ', which is not in $Nodes'
    goto 9
8   print '(a)', trim(path) // ': malformed MSH 4.1 file near "' // trim(line(1:60)) // '"'
9   close (u)
  end subroutine read_msh41

  ! The hexes (hexes(8*h), 0-based, Gmsh node order) as MSH 4.1 ASCII.
  subroutine write_msh41(path, xyz, hexes, ok)
    character(len=*), intent(in) :: path
    real(c_double), intent(in) :: xyz(:)
    integer(c_int64_t), intent(in) :: hexes(:)
    logical, intent(out) :: ok
    integer, parameter :: u = 22
    integer(c_int64_t) :: nn, nh, i
    integer :: ios, k
    real(c_double) :: lo(3), hi(3)

    nn = size(xyz, kind=c_int64_t) / 3
    nh = size(hexes, kind=c_int64_t) / 8
    lo = 0
    hi = 0
    if (nn > 0) then
      do k = 1, 3
        lo(k) = minval(xyz(k::3))
        hi(k) = maxval(xyz(k::3))
      end do
    end if
    ok = .false.
    open (unit=u, file=path, status='replace', action='write', iostat=ios)
    if (ios /= 0) then
      print '(a)', trim(path) // ': cannot write'
      return
    end if
    write (u, '(a)') '$MeshFormat', '4.1 0 8', '$EndMeshFormat'
    write (u, '(a)') '$Entities', '0 0 0 1'
    write (u, '(a,6(1x,es24.16e3),a)') '1', lo, hi, ' 0 0'
    write (u, '(a)') '$EndEntities', '$Nodes'
    write (u, '(a,i0,a,i0)') '1 ', nn, ' 1 ', nn
    write (u, '(a,i0)') '3 1 0 ', nn
    do i = 1, nn
      write (u, '(i0)') i
    end do
    do i = 0, nn - 1
      write (u, '(es24.16e3,2(1x,es24.16e3))') xyz(3 * i + 1:3 * i + 3)
    end do
    write (u, '(a)') '$EndNodes', '$Elements'
    write (u, '(a,i0,a,i0)') '1 ', nh, ' 1 ', nh
    write (u, '(a,i0)') '3 1 5 ', nh
    do i = 0, nh - 1
      write (u, '(i0,8(1x,i0))', iostat=ios) i + 1, hexes(8 * i + 1:8 * i + 8) + 1
      if (ios /= 0) exit
    end do
    if (ios == 0) write (u, '(a)', iostat=ios) '$EndElements'
    close (u)
    ok = ios == 0
    if (.not. ok) print '(a)', trim(path) // ': error while writing'
  end subroutine write_msh41
end module hexmesh_msh

! Small helpers around the ABI's status codes and scalar results.
module hexmesh_calls
  use, intrinsic :: iso_c_binding
  use hexblocks
  implicit none
contains

  ! .true. for HB_OK; otherwise prints the status and the context's message.
  logical function good(ctx, status, call_name)
    type(c_ptr), intent(in) :: ctx
    integer(c_int), intent(in) :: status
    character(len=*), intent(in) :: call_name
    good = status == HB_OK
    if (.not. good) print '(a)', 'hexmesh_f: ' // call_name // ': ' // hb_status_string(status) // ': ' // &
         hb_last_error(ctx)
  end function good

  integer(c_int64_t) function result_int(ctx, key)   ! -1 when not available
    type(c_ptr), intent(in) :: ctx
    integer(c_int), intent(in) :: key
    if (hb_get_result_int(ctx, key, result_int) /= HB_OK) result_int = -1
  end function result_int

  real(c_double) function result_double(ctx, key)    ! -1 when not available
    type(c_ptr), intent(in) :: ctx
    integer(c_int), intent(in) :: key
    if (hb_get_result_double(ctx, key, result_double) /= HB_OK) result_double = -1
  end function result_double
end module hexmesh_calls

program hexmesh
  use, intrinsic :: iso_c_binding
  use hexblocks
  use hexmesh_msh
  use hexmesh_calls
  implicit none
  character(len=4096) :: input, output
  type(c_ptr) :: ctx, p_xyz, p_hex
  real(c_double), allocatable :: xyz(:)
  integer(c_int64_t), allocatable :: tets(:)
  real(c_double), pointer :: hex_xyz(:)
  integer(c_int64_t), pointer :: hexes(:)
  integer(c_int64_t) :: n_xyz, n_hex
  integer(c_int) :: st
  logical :: ok
  integer :: rc

  if (command_argument_count() /= 2) then
    print '(a)', 'usage: hexmesh_f input.msh output.msh   (tets in, hexes out, MSH 4.1 ASCII)'
    stop 2
  end if
  call get_command_argument(1, input)
  call get_command_argument(2, output)
  print '(a)', 'HexBlocks ' // hb_version() // ' (Fortran)'

  call read_msh41(trim(input), xyz, tets, ok)
  if (.not. ok) stop 1
  print '(a,i0,a,i0,a)', 'read ' // trim(input) // ': ', size(xyz) / 3, ' nodes, ', size(tets) / 4, ' tets'

  rc = 1
  ctx = c_null_ptr
  st = hb_create(ctx)
  if (.not. good(ctx, st, 'hb_create')) goto 99
  st = hb_set_mesh(ctx, size(xyz, kind=c_int64_t) / 3, xyz, size(tets, kind=c_int64_t) / 4, tets)
  if (.not. good(ctx, st, 'hb_set_mesh')) goto 99
  deallocate (xyz, tets)                          ! the library copied them
  print '(a,i0,a,i0,a,i0,a)', 'mesh:   ', result_int(ctx, HB_RESULT_NUM_SURFACES), ' surfaces, ', &
       result_int(ctx, HB_RESULT_NUM_CURVES), ' curves, ', result_int(ctx, HB_RESULT_NUM_CORNERS), ' corners'

  st = hb_init_field(ctx)
  if (.not. good(ctx, st, 'hb_init_field')) goto 99
  print '(a,es12.5)', 'field:  energy ', result_double(ctx, HB_RESULT_ENERGY_INIT)
  st = hb_smooth(ctx)
  if (.not. good(ctx, st, 'hb_smooth')) goto 99
  print '(a,es12.5,a,i0,a)', 'smooth: energy ', result_double(ctx, HB_RESULT_ENERGY_SMOOTH), ' after ', &
       result_int(ctx, HB_RESULT_SMOOTH_ITERATIONS), ' iterations'
  st = hb_extract_graph(ctx)
  if (.not. good(ctx, st, 'hb_extract_graph')) goto 99
  print '(a,i0,a,i0,a,i0,a,i0,a)', 'graph:  ', result_int(ctx, HB_RESULT_NUM_LINES), ' singular lines (', &
       result_int(ctx, HB_RESULT_NUM_LINES_VALENCE3), ' valence 3, ', result_int(ctx, HB_RESULT_NUM_LINES_VALENCE5), &
       ' valence 5), ', result_int(ctx, HB_RESULT_NUM_BOUNDARY_LINES), ' boundary lines'

  st = hb_mesh_blocks(ctx)
  if (st == HB_ERR_NOT_IMPLEMENTED) then
    print '(a)', 'blocks: not implemented for this domain (' // hb_last_error(ctx) // '); no output written'
    rc = 0
    goto 99
  end if
  if (.not. good(ctx, st, 'hb_mesh_blocks')) goto 99
  if (.not. good(ctx, hb_get_array_double(ctx, HB_ARRAY_HEX_NODE_XYZ, p_xyz, n_xyz), 'HB_ARRAY_HEX_NODE_XYZ')) goto 99
  if (.not. good(ctx, hb_get_array_int64(ctx, HB_ARRAY_HEXES, p_hex, n_hex), 'HB_ARRAY_HEXES')) goto 99
  call c_f_pointer(p_xyz, hex_xyz, [n_xyz])      ! owned by ctx: valid until hb_destroy
  call c_f_pointer(p_hex, hexes, [n_hex])
  print '(a,i0,a,i0,a,i0,a,f7.4)', 'blocks: ', result_int(ctx, HB_RESULT_NUM_BLOCKS), ' blocks, ', n_hex / 8, &
       ' hexes, ', n_xyz / 3, ' nodes, min scaled Jacobian ', result_double(ctx, HB_RESULT_HEX_MIN_SCALED_JACOBIAN)
  call write_msh41(trim(output), hex_xyz, hexes, ok)
  if (.not. ok) goto 99
  print '(a)', 'wrote ' // trim(output)
  rc = 0

99 call hb_destroy(ctx)
  if (rc /= 0) stop 1

end program hexmesh
