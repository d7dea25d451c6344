#include "tendril/factory_context.hpp"

namespace tendril {
namespace {
thread_local const Model* current = nullptr;
}  // namespace

const Model* model_for_factory() { return current; }

FactoryModelScope::FactoryModelScope(const Model* model) : previous_(current) { current = model; }
FactoryModelScope::~FactoryModelScope() { current = previous_; }

}  // namespace tendril
