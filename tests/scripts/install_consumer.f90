! Built by check_install.sh against the INSTALLED module (.mod) and libraries only.
program install_consumer
  use, intrinsic :: iso_c_binding
  use hexblocks
  implicit none
  type(c_ptr) :: ctx
  integer(c_int64_t) :: iv
  if (hb_create(ctx) /= HB_OK) stop 1
  if (hb_get_param_int(ctx, HB_PARAM_SMOOTH_MAX_ITERATIONS, iv) /= HB_OK) stop 1
  if (hb_set_param_int(ctx, HB_PARAM_NUM_THREADS, -1_c_int64_t) /= HB_ERR_OUT_OF_RANGE) stop 1
  if (index(hb_last_error(ctx), 'num_threads') == 0) stop 1
  if (hb_version_number() /= HB_MODULE_VERSION_NUMBER) stop 1
  print '(a,i0)', 'Fortran consumer: HexBlocks ' // hb_version() // ', smooth_max_iterations = ', iv
  call hb_destroy(ctx)
end program install_consumer
