// Dispatch table rows: geometric products, left types 15..22 of the registry (see dispatch_rows.hpp).
#include "dispatch_row_impl.hpp"

template struct versor::ga::runtime::detail::Row<0, 15>;
template struct versor::ga::runtime::detail::Row<0, 16>;
template struct versor::ga::runtime::detail::Row<0, 17>;
template struct versor::ga::runtime::detail::Row<0, 18>;
template struct versor::ga::runtime::detail::Row<0, 19>;
template struct versor::ga::runtime::detail::Row<0, 20>;
template struct versor::ga::runtime::detail::Row<0, 21>;
template struct versor::ga::runtime::detail::Row<0, 22>;
