// Batch calls that use every core: many independent clips or Boolean
// operations in one call, results in input order, identical to the one-by-one
// calls whatever the number of threads (core/parallel.hpp's loop).
//
//   boolean_batch<K>(op, cases, options, jobs)   op(a, b) of every case
//   clip_batch<K>(polygons, window, options, jobs)   every polygon clipped
//
// jobs: threads to use (0: every hardware thread; 1: the calling thread
// only). Errors: the first failing input's (in input order), with its index
// in the message ("case 3: ...", "polygon 3: ..."), as the same type
// (InvalidInput or LimitExceeded); std::bad_alloc as it is.
// Memory: every thread's workspaces are trimmed after each call, as for
// single calls; the results are the only thing kept.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "clipkit/clip/boolean.hpp"
#include "clipkit/clip/polygon_clip.hpp"
#include "clipkit/core/error.hpp"
#include "clipkit/core/parallel.hpp"
#include "clipkit/core/polygon.hpp"

namespace clipkit {

template <class T>
struct BooleanCase {
  MultiPolygon<T> a, b;
};

namespace batch_detail {
template <class F>
void run_indexed(std::size_t n, unsigned jobs, const char* what, F&& f) {
  parallel_for(n, jobs, [&](std::size_t i) {
    try {
      f(i);
    } catch (const LimitExceeded& e) {
      throw LimitExceeded(std::string(what) + " " + std::to_string(i) + ": " + e.what());
    } catch (const InvalidInput& e) {
      throw InvalidInput(std::string(what) + " " + std::to_string(i) + ": " + e.what());
    }
  });
}
}  // namespace batch_detail

template <Kernel K>
std::vector<BooleanResult<typename K::FT>> boolean_batch(
    BooleanOp op, std::span<const BooleanCase<typename K::FT>> cases,
    const BooleanOptions& opt = {}, unsigned jobs = 0) {
  std::vector<BooleanResult<typename K::FT>> out(cases.size());
  batch_detail::run_indexed(cases.size(), jobs, "case", [&](std::size_t i) {
    out[i] = boolean_op<K>(op, cases[i].a, cases[i].b, opt);
  });
  return out;
}

template <Kernel K>
std::vector<MultiPolygon<typename K::FT>> clip_batch(
    std::span<const Polygon<typename K::FT>> polygons, const Box2<typename K::FT>& window,
    const PolygonClipOptions& opt = {}, unsigned jobs = 0) {
  PolygonClipOptions o = opt;
  o.path = nullptr;  // one polygon's path: not meaningful for a batch
  std::vector<MultiPolygon<typename K::FT>> out(polygons.size());
  batch_detail::run_indexed(polygons.size(), jobs, "polygon", [&](std::size_t i) {
    out[i] = clip_polygon<K>(polygons[i], window, o);
  });
  return out;
}

}  // namespace clipkit
