#pragma once
// The finalized model of the scene whose integrator is being built, for a factory that decides
// something depending on the model (the static integrator's control node) when the scene is
// checked, with the key's location, instead of when the run starts. The scene loader sets it
// around the integrator factory's call (on the loading thread); null anywhere else.
namespace tendril {

class Model;

const Model* model_for_factory();

// Sets model_for_factory() for its lifetime (restores the previous value after).
class FactoryModelScope {
 public:
  explicit FactoryModelScope(const Model* model);
  ~FactoryModelScope();
  FactoryModelScope(const FactoryModelScope&) = delete;
  FactoryModelScope& operator=(const FactoryModelScope&) = delete;

 private:
  const Model* previous_;
};

}  // namespace tendril
