# Runs sortlast_mpi_check under mpirun with 2, 3, 4 and 8 ranks (oversubscribed
# on a small machine); skipped (77) where mpirun is absent.
set -uo pipefail
check="$1"
command -v mpirun >/dev/null || { echo "SKIP: no mpirun (install openmpi-bin: scripts/install-deps.sh)"; exit 77; }
# Root in CI containers; one thread per rank, no network probing.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader OMPI_MCA_plm=isolated
export OMPI_MCA_rmaps_base_oversubscribe=1 LP_NUM_THREADS=1
failures=0
for n in 2 3 4 8; do
  if timeout 120 mpirun --oversubscribe -np "$n" "$check"; then
    echo "ok: mpirun -np $n"
  else
    echo "FAIL: mpirun -np $n"
    failures=$((failures + 1))
  fi
done
[ "$failures" -eq 0 ] && echo "all checks passed" || exit 1
