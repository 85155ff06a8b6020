//! `hmmwv-capi`: the published HMMWV model behind plain C functions (`hmmwv_new`,
//! `hmmwv_rhs`, ..., `HmmwvStatus`, `HMMWV_NX`), made by `model_capi::export!`. The
//! header `include/hmmwv.h` is the one the library produces (`c_header()`;
//! `tests/c_api.rs` fails when the committed header is stale).

model_capi::export!(vehicle::hmmwv::Hmmwv14Published, "hmmwv");
