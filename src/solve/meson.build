libisd_src += files(
  'interrupt.c',
)
