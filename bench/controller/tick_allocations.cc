#include "bench/controller/tick_allocations.h"

#include <atomic>
#include <cerrno>
#include <cstdlib>

// Every heap allocation of the process goes through malloc: operator new (libstdc++), Eigen's
// matrices (its aligned malloc is malloc on x86-64), Simbody, ALGLIB. The bench's executable
// defines the malloc family, which the dynamic linker then binds every library to (symbol
// interposition), and forwards to glibc's own entry points, counting the calls.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t align, std::size_t size);
void __libc_free(void* p);
}

namespace {
std::atomic<std::uint64_t> g_allocations{0};
void Counted() { g_allocations.fetch_add(1, std::memory_order_relaxed); }
}  // namespace

extern "C" {
void* malloc(std::size_t size) {
  Counted();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  Counted();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  Counted();
  return __libc_realloc(p, size);
}
void* memalign(std::size_t align, std::size_t size) {
  Counted();
  return __libc_memalign(align, size);
}
void* aligned_alloc(std::size_t align, std::size_t size) {
  Counted();
  return __libc_memalign(align, size);
}
int posix_memalign(void** out, std::size_t align, std::size_t size) {
  Counted();
  void* p = __libc_memalign(align, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }
}

namespace ukemi::bench {

std::uint64_t AllocationCount() { return g_allocations.load(std::memory_order_relaxed); }

namespace {

/// Forwards every query to `model` and adds what each allocates to `allocations`.
class CountingModel final : public RobotModel {
  /// f(), with what it allocates added to allocations_ and to the query's own count.
  template <typename F>
  decltype(auto) Count(const char* query, F&& f) const {
    const std::uint64_t before = AllocationCount();
    decltype(auto) result = f();
    const std::uint64_t n = AllocationCount() - before;
    allocations_ += n;
    if (queries_ != nullptr) {  // After the count: the bookkeeping is not the query's.
      QueryAllocations& q = (*queries_)[query];
      ++q.calls;
      q.allocations += n;
    }
    return result;
  }

 public:
  const RobotModel* model = nullptr;
  int nv() const override { return model->nv(); }
  int num_joints() const override { return model->num_joints(); }
  int joint_velocity_offset() const override { return model->joint_velocity_offset(); }
  const std::vector<std::string>& joint_names() const override { return model->joint_names(); }
  const Eigen::VectorXd& joint_lower() const override { return model->joint_lower(); }
  const Eigen::VectorXd& joint_upper() const override { return model->joint_upper(); }
  const Eigen::VectorXd& joint_effort() const override { return model->joint_effort(); }
  const Eigen::VectorXd& joint_velocity_limit() const override {
    return model->joint_velocity_limit();
  }
  double total_mass() const override { return model->total_mass(); }
  const Eigen::VectorXd& generalized_velocity() const override {
    return Count("generalized_velocity",
                 [&]() -> decltype(auto) { return model->generalized_velocity(); });
  }
  const Eigen::VectorXd& joint_q() const override {
    return Count("joint_q", [&]() -> decltype(auto) { return model->joint_q(); });
  }
  const Eigen::VectorXd& joint_qd() const override {
    return Count("joint_qd", [&]() -> decltype(auto) { return model->joint_qd(); });
  }
  FrameId FindFrame(const std::string& frame) const override {
    ++find_frame_;
    return Count("FindFrame", [&] { return model->FindFrame(frame); });
  }
  void CalcMassMatrix(Eigen::MatrixXd& H) const override {
    Count("CalcMassMatrix", [&] {
      model->CalcMassMatrix(H);
      return 0;
    });
  }
  void CalcBias(Eigen::VectorXd& c) const override {
    Count("CalcBias", [&] {
      model->CalcBias(c);
      return 0;
    });
  }
  Eigen::Vector3d CalcPointPosition(FrameId f, const Eigen::Vector3d& p) const override {
    return Count("CalcPointPosition", [&] { return model->CalcPointPosition(f, p); });
  }
  void CalcPointJacobian(FrameId f, const Eigen::Vector3d& p,
                         Eigen::Ref<Eigen::MatrixXd> J) const override {
    Count("CalcPointJacobian", [&] {
      model->CalcPointJacobian(f, p, J);
      return 0;
    });
  }
  Eigen::Vector3d CalcPointJdotV(FrameId f, const Eigen::Vector3d& p) const override {
    return Count("CalcPointJdotV", [&] { return model->CalcPointJdotV(f, p); });
  }
  Eigen::Matrix3d CalcFrameRotation(FrameId f) const override {
    return Count("CalcFrameRotation", [&] { return model->CalcFrameRotation(f); });
  }
  Eigen::Vector3d Com() const override {
    return Count("Com", [&] { return model->Com(); });
  }
  void CalcComJacobian(Eigen::Ref<Eigen::MatrixXd> J) const override {
    Count("CalcComJacobian", [&] {
      model->CalcComJacobian(J);
      return 0;
    });
  }
  Eigen::Vector3d ComJdotV() const override {
    return Count("ComJdotV", [&] { return model->ComJdotV(); });
  }
  Eigen::Vector3d RelativePointPositionAt(const Eigen::VectorXd& q, const std::string& frame,
                                          const Eigen::Vector3d& p,
                                          const std::string& reference) const override {
    return Count("RelativePointPositionAt",
                 [&] { return model->RelativePointPositionAt(q, frame, p, reference); });
  }

  /// Where each query's calls and allocations are added up (null: nowhere).
  void set_queries(std::map<const char*, QueryAllocations>* q) { queries_ = q; }
  std::uint64_t allocations() const { return allocations_; }
  int find_frame_calls() const { return find_frame_; }
  void Reset() {
    allocations_ = 0;
    find_frame_ = 0;
  }

 private:
  mutable std::uint64_t allocations_ = 0;
  mutable int find_frame_ = 0;
  std::map<const char*, QueryAllocations>* queries_ = nullptr;
};

class CountingHook final : public ControlHook {
 public:
  CountingHook(std::unique_ptr<ControlHook> inner, std::map<std::string, TickAllocations>* out)
      : inner_(std::move(inner)), out_(out) {}
  void Tick(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd) override {
    counting_.model = &model;
    counting_.Reset();
    const std::string phase = inner_->phase();  // Before the tick: the phase it runs in.
    counting_.set_queries(&(*out_)[phase].queries);
    const std::uint64_t before = AllocationCount();
    inner_->Tick(s, counting_, cmd);
    const std::uint64_t total = AllocationCount() - before;
    TickAllocations& a = (*out_)[phase];
    counting_.set_queries(nullptr);
    a.total.push_back(total);
    a.model.push_back(counting_.allocations());
    a.find_frame.push_back(counting_.find_frame_calls());
  }
  std::string phase() const override { return inner_->phase(); }
  void Finish(ControllerLog& log) override { inner_->Finish(log); }

 private:
  std::unique_ptr<ControlHook> inner_;
  std::map<std::string, TickAllocations>* out_;
  CountingModel counting_;
};

}  // namespace

std::unique_ptr<ControlHook> CountAllocations(std::unique_ptr<ControlHook> inner,
                                              std::map<std::string, TickAllocations>* out) {
  return std::make_unique<CountingHook>(std::move(inner), out);
}

}  // namespace ukemi::bench
