#include "bench/controller/tick_allocations.h"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<std::uint64_t> g_allocations{0};

void* Allocate(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* AllocateAligned(std::size_t size, std::align_val_t align) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const auto a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
}  // namespace

// The replaceable global allocation functions (every new of the program goes through them).
void* operator new(std::size_t size) { return Allocate(size); }
void* operator new[](std::size_t size) { return Allocate(size); }
void* operator new(std::size_t size, std::align_val_t a) { return AllocateAligned(size, a); }
void* operator new[](std::size_t size, std::align_val_t a) { return AllocateAligned(size, a); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& t) noexcept {
  return operator new(size, t);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace ukemi::bench {

std::uint64_t AllocationCount() { return g_allocations.load(std::memory_order_relaxed); }

namespace {

/// Forwards every query to `model` and adds what each allocates to `allocations`.
class CountingModel final : public RobotModel {
  /// f(), with what it allocates added to allocations_.
  template <typename F>
  auto Count(F&& f) const {
    const std::uint64_t before = AllocationCount();
    auto result = f();
    allocations_ += AllocationCount() - before;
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
  Eigen::VectorXd generalized_velocity() const override {
    return Count([&] { return model->generalized_velocity(); });
  }
  Eigen::VectorXd joint_q() const override {
    return Count([&] { return model->joint_q(); });
  }
  Eigen::VectorXd joint_qd() const override {
    return Count([&] { return model->joint_qd(); });
  }
  FrameId FindFrame(const std::string& frame) const override {
    ++find_frame_;
    return Count([&] { return model->FindFrame(frame); });
  }
  void CalcMassMatrix(Eigen::MatrixXd& H) const override {
    Count([&] {
      model->CalcMassMatrix(H);
      return 0;
    });
  }
  void CalcBias(Eigen::VectorXd& c) const override {
    Count([&] {
      model->CalcBias(c);
      return 0;
    });
  }
  Eigen::Vector3d CalcPointPosition(FrameId f, const Eigen::Vector3d& p) const override {
    return Count([&] { return model->CalcPointPosition(f, p); });
  }
  void CalcPointJacobian(FrameId f, const Eigen::Vector3d& p,
                         Eigen::Ref<Eigen::MatrixXd> J) const override {
    Count([&] {
      model->CalcPointJacobian(f, p, J);
      return 0;
    });
  }
  Eigen::Vector3d CalcPointJdotV(FrameId f, const Eigen::Vector3d& p) const override {
    return Count([&] { return model->CalcPointJdotV(f, p); });
  }
  Eigen::Matrix3d CalcFrameRotation(FrameId f) const override {
    return Count([&] { return model->CalcFrameRotation(f); });
  }
  Eigen::Vector3d Com() const override {
    return Count([&] { return model->Com(); });
  }
  void CalcComJacobian(Eigen::Ref<Eigen::MatrixXd> J) const override {
    Count([&] {
      model->CalcComJacobian(J);
      return 0;
    });
  }
  Eigen::Vector3d ComJdotV() const override {
    return Count([&] { return model->ComJdotV(); });
  }
  Eigen::Vector3d RelativePointPositionAt(const Eigen::VectorXd& q, const std::string& frame,
                                          const Eigen::Vector3d& p,
                                          const std::string& reference) const override {
    return Count([&] { return model->RelativePointPositionAt(q, frame, p, reference); });
  }

  std::uint64_t allocations() const { return allocations_; }
  int find_frame_calls() const { return find_frame_; }
  void Reset() {
    allocations_ = 0;
    find_frame_ = 0;
  }

 private:
  mutable std::uint64_t allocations_ = 0;
  mutable int find_frame_ = 0;
};

class CountingHook final : public ControlHook {
 public:
  CountingHook(std::unique_ptr<ControlHook> inner, std::map<std::string, TickAllocations>* out)
      : inner_(std::move(inner)), out_(out) {}
  void Tick(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd) override {
    counting_.model = &model;
    counting_.Reset();
    const std::string phase = inner_->phase();  // Before the tick: the phase it runs in.
    const std::uint64_t before = AllocationCount();
    inner_->Tick(s, counting_, cmd);
    const std::uint64_t total = AllocationCount() - before;
    TickAllocations& a = (*out_)[phase];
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
