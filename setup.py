from glob import glob

from setuptools import find_packages, setup

package_name = 'cpg_ros'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/config', glob('config/*.yaml')),
        ('share/' + package_name + '/config/robots', glob('config/robots/*.yaml')),
        ('share/' + package_name + '/config/cost_tables', glob('config/cost_tables/*.yaml')),
        ('share/' + package_name + '/config/urdf', glob('config/urdf/*.urdf')),
        ('share/' + package_name + '/config/foxglove', glob('config/foxglove/*.json')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='cpg_ros maintainers',
    maintainer_email='cpg_ros@example.com',
    description='Central pattern generator (Golubitsky et al. 1998) for legged robots',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'cpg = cpg_ros.cli:main',
            'cpg_node = cpg_ros.ros.cpg_node:main',
            'cpg_monitor = cpg_ros.ros.cpg_monitor:main',
            'cpg_sim = cpg_ros.ros.cpg_sim:main',
        ],
    },
)
